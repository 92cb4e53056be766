"""The `smc-cosim` command: `smc-cosim sweep ...`, `smc-cosim analyze ...`, `smc-cosim plot
...` and `smc-cosim pil ...` go to their own command lines (smc_cosim.sweep.cli,
smc_cosim.analysis.cli, smc_cosim.plot, smc_cosim.pil); anything else runs the scenarios
(smc_cosim.run, whose --help says how)."""

from __future__ import annotations

import sys

from . import run


def main(arguments: list[str] | None = None) -> None:
    arguments = sys.argv[1:] if arguments is None else arguments
    if arguments[:1] == ["plot"]:
        from . import plot

        return plot.main(arguments[1:])
    if arguments[:1] == ["pil"]:
        from . import pil

        return pil.main(arguments[1:])
    if arguments[:1] == ["sweep"]:
        from .sweep.cli import main as command

        return command(arguments[1:])
    if arguments[:1] == ["analyze"]:
        try:
            from .analysis.cli import main as command
        except ImportError as error:
            from .sweep.cli import EXTRA

            raise SystemExit(f"smc-cosim analyze: needs {EXTRA}; {error}") from None
        return command(arguments[1:])
    return run.main(arguments)
