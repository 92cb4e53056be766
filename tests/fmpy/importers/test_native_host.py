"""Plain C hosts (tests/hosts/lifecycle_cycles.c through FMI 2.0, lifecycle_cycles_fmi3.c
through FMI 3.0) run 10,000 whole lifecycles of each packaged binary under valgrind's
memcheck: nothing may leak and nothing may be misused."""

import re
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from ..archives import ARCHIVES, ROOT, archive

# FMI version: (host source, binary folder, the description's token attribute)
STANDARDS = {
    2: ("lifecycle_cycles.c", "linux64", "guid"),
    3: ("lifecycle_cycles_fmi3.c", "x86_64-linux", "instantiationToken"),
}


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hosts")
    built = {}
    for fmi, (source, *_) in STANDARDS.items():
        binary = folder / source.removesuffix(".c")
        subprocess.run(["cc", "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(binary),
                        str(ROOT / "tests" / "hosts" / source), "-ldl"], check=True)
        built[fmi] = binary
    return built


@pytest.mark.parametrize("fmi", STANDARDS)
@pytest.mark.parametrize("model", ARCHIVES)
def test_ten_thousand_lifecycles_under_valgrind_lose_no_byte(hosts, fmi, model, tmp_path):
    _, platform, token_attribute = STANDARDS[fmi]
    path = archive(model, fmi)
    description = read_model_description(str(path))
    # the first Real input, which every model has
    input_vr = next(v.valueReference for v in description.modelVariables
                    if v.causality == "input" and v.type in ("Real", "Float64"))
    with zipfile.ZipFile(path) as zf:
        library = zf.extract(f"binaries/{platform}/{model}.so", tmp_path)
        token = re.search(rf'{token_attribute}="([^"]+)"', zf.read("modelDescription.xml").decode())[1]
    run = subprocess.run(
        ["valgrind", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect,possible",
         "--error-exitcode=9", str(hosts[fmi]), library, token, str(input_vr), "10000"],
        capture_output=True, text=True,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    # a refused call per cycle, and instantiated, initialized, terminated every other cycle
    assert "10000 cycles, 25000 log lines" in run.stdout
    assert "ERROR SUMMARY: 0 errors" in run.stderr
    in_use = re.search(r"in use at exit: ([\d,]+) bytes", run.stderr)
    assert in_use and in_use.group(1) == "0", run.stderr[-3000:]
