"""Co-simulation of the SwitchedManipulator and SmcDoController FMUs with fmpy: the master,
the scenarios, metrics and figures. Scripts and tests import it; it runs only the archives."""

from importlib import metadata as _metadata
from pathlib import Path as _Path

try:
    __version__ = _metadata.version("smc-cosim")
except _metadata.PackageNotFoundError:  # run from a checkout, not installed
    import tomllib as _tomllib

    with open(_Path(__file__).resolve().parents[1] / "pyproject.toml", "rb") as _file:
        __version__ = _tomllib.load(_file)["project"]["version"]
