"""What an importer sees before it runs anything: the archive layout, the model description,
the Linux binary's exported symbols (test_platforms.py checks every platform's binary)."""

import subprocess
import zipfile

from conftest import PLATFORMS, ROOT, archive
from exports import EXPORTED_FUNCTIONS
from fmpy import read_model_description
from fmpy.validation import validate_fmu


def extracted_binary(model, tmp_path):
    with zipfile.ZipFile(archive(model)) as zf:
        return zf.extract(f"binaries/linux64/{model}.so", tmp_path)


def test_fmpy_validation_finds_no_problem(any_archive):
    assert validate_fmu(str(archive(any_archive))) == []


def test_archive_holds_the_committed_description_every_platforms_binary_and_documentation(any_archive):
    model = any_archive
    with zipfile.ZipFile(archive(model)) as zf:
        names = set(zf.namelist())
        assert names == {
            "modelDescription.xml",
            *(f"binaries/{folder}/{model}.{extension}" for folder, extension in PLATFORMS.items()),
            "documentation/index.html",
        }
        committed = (ROOT / "modelDescription" / f"{model}.xml").read_bytes()
        assert zf.read("modelDescription.xml") == committed
        page = zf.read("documentation/index.html").decode()
    for variable in read_model_description(str(archive(model))).modelVariables:
        assert f"<td>{variable.name}</td>" in page


def test_description_declares_the_paper_scenario_and_what_the_binary_can_do(any_archive):
    md = read_model_description(str(archive(any_archive)))
    cs = md.coSimulation
    assert cs.modelIdentifier == any_archive
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions
    assert (md.defaultExperiment.startTime, md.defaultExperiment.stopTime) == ("0", "20")
    assert md.defaultExperiment.stepSize == "0.001"
    for variable in md.modelVariables:
        assert variable.description, f"{variable.name} has no description"
        if variable.type == "Real" and variable.causality != "independent":
            assert variable.unit, f"{variable.name} has no unit"


def test_controller_output_u_depends_exactly_on_the_measurements_and_reference_inputs():
    md = read_model_description(str(archive("SmcDoController")))
    outputs = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    measured = {"theta", "omega", "sigma", "r", "r_dot", "r_ddot"}
    assert outputs["u"] == outputs["u_demand"] == outputs["u_saturated"] == measured
    # per-mode observers: the estimate the law uses is the active mode's
    assert outputs["f_hat"] == {"sigma"} and outputs["x_hat"] == set()


def test_binary_exports_the_functions_of_both_standards_and_nothing_else(any_archive, tmp_path):
    binary = extracted_binary(any_archive, tmp_path)
    listing = subprocess.run(
        ["nm", "-D", "--defined-only", binary], capture_output=True, text=True, check=True
    ).stdout
    exported = sorted(line.split()[-1] for line in listing.splitlines() if line.strip())
    assert exported == EXPORTED_FUNCTIONS
