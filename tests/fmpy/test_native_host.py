"""A plain C host (tests/hosts/lifecycle_cycles.c) runs 10,000 whole lifecycles of each
packaged binary under valgrind's memcheck: nothing may leak and nothing may be misused."""

import re
import subprocess
import zipfile

import pytest

from conftest import ROOT, archive


@pytest.fixture(scope="module")
def host(tmp_path_factory):
    binary = tmp_path_factory.mktemp("host") / "lifecycle_cycles"
    source = ROOT / "tests" / "hosts" / "lifecycle_cycles.c"
    subprocess.run(["cc", "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(binary), str(source), "-ldl"], check=True)
    return binary


@pytest.mark.parametrize(
    "model, input_name",
    [("SwitchedManipulator", "u"), ("SmcDoController", "theta"), ("ClosedLoop", "controller.r")],
)
def test_ten_thousand_lifecycles_under_valgrind_lose_no_byte(host, model, input_name, tmp_path):
    from fmpy import read_model_description

    description = read_model_description(str(archive(model)))
    input_vr = next(v.valueReference for v in description.modelVariables if v.name == input_name)
    with zipfile.ZipFile(archive(model)) as zf:
        library = zf.extract(f"binaries/linux64/{model}.so", tmp_path)
    run = subprocess.run(
        ["valgrind", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect,possible",
         "--error-exitcode=9", str(host), library, description.guid, str(input_vr), "10000"],
        capture_output=True, text=True,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    assert "10000 cycles, 25000 log lines" in run.stdout
    assert "ERROR SUMMARY: 0 errors" in run.stderr
    in_use = re.search(r"in use at exit: ([\d,]+) bytes", run.stderr)
    assert in_use and in_use.group(1) == "0", run.stderr[-3000:]
