"""Where the archives, the scenarios and the loop's topology are, in a checkout and in an
installed package alike.

An installed package carries them under `smc_cosim/data/`, in the checkout's own layout
(`dist/`, `scenarios/`, `modelDescription/ClosedLoop.toml`; see pyproject.toml), so that
every path below is the same relative to `ROOT` in both."""

from __future__ import annotations

from pathlib import Path

_CHECKOUT = Path(__file__).resolve().parents[1]
_PACKAGED = Path(__file__).resolve().parent / "data"

# a checkout is recognised by its topology file, which the package data mirrors
IN_CHECKOUT = (_CHECKOUT / "modelDescription" / "ClosedLoop.toml").is_file()
ROOT = _CHECKOUT if IN_CHECKOUT else _PACKAGED

DIST = ROOT / "dist"
TOPOLOGY = ROOT / "modelDescription" / "ClosedLoop.toml"
SCENARIO_FILE = ROOT / "scenarios" / "paper.toml"
# results go beside the checkout's sources, or where an installed command is run
RESULTS = _CHECKOUT / "results" if IN_CHECKOUT else Path.cwd() / "results"

FMI_VERSIONS = (2, 3)


def archive(model: str, fmi: int = 2) -> Path:
    """Where the packager writes `model`'s archive for FMI `fmi`.0."""
    if fmi not in FMI_VERSIONS:
        raise ValueError(f"FMI {fmi}: choose one of {', '.join(map(str, FMI_VERSIONS))}")
    return (DIST if fmi == 2 else DIST / f"fmi{fmi}") / f"{model}.fmu"
