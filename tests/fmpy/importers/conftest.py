"""What the platform tests share: the installed tools they need, and each platform's binary
out of its archive."""

import shutil
import zipfile
from pathlib import Path

import pytest

from ..archives import FMI3_ONLY, PLATFORMS, archive

# FMI 2.0 platform folder -> the FMI 3.0 folder of the same x86_64 or aarch64 binary
FMI3_FOLDER = {"linux64": "x86_64-linux", "aarch64-linux": "aarch64-linux", "win64": "x86_64-windows",
               "wasm32-wasip2": "wasm32-wasip2"}


def tool(*names: str, package: str) -> str:
    for name in names:
        found = shutil.which(name)  # an absolute path too, when it is executable
        if found:
            return found
    pytest.fail(f"none of {', '.join(names)} is installed: apt-get install {package}")


@pytest.fixture(scope="module")
def binary(tmp_path_factory):
    """binary(platform, model, fmi=2): the path of the model's binary for that platform, out
    of its FMI `fmi`.0 archive (FMI 3.0's for a platform only FMI 3.0 names), extracted once."""
    folder = tmp_path_factory.mktemp("binaries")
    found = {}

    def get(platform: str, model: str, fmi: int = 2) -> Path:
        fmi = 3 if platform in FMI3_ONLY else fmi
        if (platform, model, fmi) not in found:
            inside = platform if fmi == 2 else FMI3_FOLDER[platform]
            member = f"binaries/{inside}/{model}.{PLATFORMS[platform]}"
            packed = archive(model, fmi)
            with zipfile.ZipFile(packed) as zf:
                if member not in zf.namelist():
                    pytest.fail(f"{packed} ships no {member}")
                found[platform, model, fmi] = Path(zf.extract(member, folder / f"fmi{fmi}"))
        return found[platform, model, fmi]

    return get
