"""A progress bar for the long commands (sweeps and analyses): tqdm's, on a terminal only."""

from __future__ import annotations

import shutil
import sys


class ProgressBar:
    """tqdm's bar on stderr when it is a terminal and not `quiet`; nothing otherwise. A
    pseudo-terminal that reports no size (0 x 0, as under `script` or a CI runner) counts as
    80 x 24: tqdm would hide a bar beyond a screen of 0 rows, and print nothing at all."""

    def __init__(self, total: int, description: str | None = None, quiet: bool = False):
        self.bar = None
        if not quiet and sys.stderr.isatty():
            from tqdm import tqdm

            size = shutil.get_terminal_size((80, 24))
            self.bar = tqdm(total=total, desc=description, unit="run", smoothing=0.1, ncols=size.columns,
                            nrows=size.lines, file=sys.stderr)

    def update(self, runs: int) -> None:
        if self.bar is not None:
            self.bar.update(runs)

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        if self.bar is not None:
            self.bar.close()
