"""What an importer sees before it runs anything, in both standards: the archive layout, the
model description, the documentation page and the Linux binary's exported symbols
(test_platforms.py checks every platform's binary).

The FMI 3.0 archive, dist/fmi3/<model>.fmu, carries the description that the packager derives
from the committed FMI 2.0 one, the same library as the FMI 2.0 archive of the same name under
the FMI 3.0 platform folders (one architecture each on macOS, the slices of the FMI 2.0
archive's universal binary), and a documentation page generated from that description and
the model's hand-written part.

FMU_PACKAGE_OUT names another directory that `fmu-package --out` wrote (default dist/), and
FMU_PACKAGE_PLATFORMS the platforms it was given (default all five), so that the tests run
on archives packaged for one platform: `cargo run -p fmu-package -- --platform linux64 --out
/tmp/x`, then `FMU_PACKAGE_OUT=/tmp/x FMU_PACKAGE_PLATFORMS=linux64 pytest
tests/fmpy/importers/test_archives.py`."""

import hashlib
import os
import re
import subprocess
import zipfile
from html.parser import HTMLParser
from pathlib import Path
from xml.etree import ElementTree

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from ..archives import ARCHIVES, DIST, FMI3_ONLY, PLATFORMS, ROOT, WASM_MANIFEST
from . import macho
from .exports import EXPORTED_FUNCTIONS

OUT = Path(os.environ.get("FMU_PACKAGE_OUT", DIST))
PACKAGED_PLATFORMS = os.environ.get("FMU_PACKAGE_PLATFORMS", " ".join(PLATFORMS)).split()
# FMI 2.0 platform folder -> the FMI 3.0 folders of its architectures, with Mach-O's names
FMI3_FOLDERS = {
    "linux64": {"x86_64-linux": None},
    "aarch64-linux": {"aarch64-linux": None},
    "win64": {"x86_64-windows": None},
    "darwin64": {"x86_64-darwin": "x86_64", "aarch64-darwin": "arm64"},
    "wasm32-wasip2": {"wasm32-wasip2": None},
}
FMI2_TO_FMI3_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}


@pytest.fixture(params=ARCHIVES)
def any_archive(request) -> str:
    return request.param


def packaged(model: str, fmi: int) -> Path:
    """OUT/<model>.fmu, or for FMI 3.0 OUT/fmi3/<model>.fmu; a missing one fails the test."""
    path = (OUT if fmi == 2 else OUT / f"fmi{fmi}") / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-package` first")
    return path


def binary_folders(platform: str, fmi: int) -> list[str]:
    """The folders under binaries/ of one platform's library: FMI 2.0's one, FMI 3.0's one per
    architecture."""
    if fmi == 2:
        return [] if platform in FMI3_ONLY else [platform]
    return list(FMI3_FOLDERS[platform])


def derived_token(xml: str) -> str:
    """The token the packager derives: the SHA-256 of the description with the token's value
    blanked, its first 16 bytes in the braced 8-4-4-4-12 form."""
    blanked, count = re.subn(r'instantiationToken="[^"]*"', 'instantiationToken=""', xml, count=1)
    assert count == 1, "no instantiationToken attribute"
    digest = hashlib.sha256(blanked.encode()).hexdigest()[:32]
    return "{" + "-".join((digest[:8], digest[8:12], digest[12:16], digest[16:20], digest[20:])) + "}"


class Page(HTMLParser):
    """The text of a page, and of every cell of each table by the table's id, row by row."""

    def __init__(self):
        super().__init__()
        self.text = ""
        self.tables: dict[str, list[list[str]]] = {}
        self.table = None
        self.cell = None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.table = self.tables.setdefault(dict(attrs).get("id", ""), [])
        elif tag == "tr" and self.table is not None:
            self.table.append([])
        elif tag == "td" and self.table is not None:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None:
            self.table[-1].append(self.cell)
            self.cell = None
        elif tag == "table":
            self.table = None

    def handle_data(self, data):
        self.text += data
        if self.cell is not None:
            self.cell += data


def page(model: str, fmi: int) -> Page:
    with zipfile.ZipFile(packaged(model, fmi)) as zf:
        parsed = Page()
        parsed.feed(zf.read("documentation/index.html").decode())
    return parsed


def test_there_is_an_fmi3_archive_for_every_fmi2_one():
    assert sorted(p.stem for p in (OUT / "fmi3").glob("*.fmu")) == sorted(ARCHIVES)


@pytest.mark.parametrize("fmi", [2, 3])
def test_fmpy_validation_finds_no_problem(any_archive, fmi):
    assert validate_fmu(str(packaged(any_archive, fmi))) == []


@pytest.mark.parametrize("fmi", [2, 3])
def test_archive_holds_the_description_every_platforms_binary_and_documentation(any_archive, fmi):
    model = any_archive
    with zipfile.ZipFile(packaged(model, fmi)) as zf:
        names = set(zf.namelist())
        description = zf.read("modelDescription.xml")
        page = zf.read("documentation/index.html").decode()
    expected = {"modelDescription.xml", "documentation/index.html"}
    for platform in PACKAGED_PLATFORMS:
        expected |= {f"binaries/{folder}/{model}.{PLATFORMS[platform]}" for folder in binary_folders(platform, fmi)}
    if fmi == 3 and "wasm32-wasip2" in PACKAGED_PLATFORMS:
        expected.add(WASM_MANIFEST)
    assert names == expected
    if fmi == 2:
        # the FMI 2.0 description is the committed file; the FMI 3.0 one is derived from it
        # (test_description_lists_the_fmi2_archives_variables_with_fmi3_types)
        assert description == (ROOT / "modelDescription" / f"{model}.xml").read_bytes()
    for variable in read_model_description(str(packaged(model, fmi))).modelVariables:
        assert f"<td>{variable.name}</td>" in page


def test_fmi2_description_declares_what_the_binary_can_do(any_archive):
    cs = read_model_description(str(packaged(any_archive, 2))).coSimulation
    assert cs.modelIdentifier == any_archive
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions


# the paper's archives, named: what they declare is a property of these models, not a rule
# for every model of the layer (the example's lag runs 5 s at 10 ms)
@pytest.mark.parametrize("model", ["ClosedLoop", "SmcDoController", "SwitchedManipulator"])
def test_the_papers_archives_declare_its_scenario_and_every_variables_meaning(model):
    md = read_model_description(str(packaged(model, 2)))
    assert (md.defaultExperiment.startTime, md.defaultExperiment.stopTime) == ("0", "20")
    assert md.defaultExperiment.stepSize == "0.001"
    for variable in md.modelVariables:
        assert variable.description, f"{variable.name} has no description"
        if variable.type == "Real" and variable.causality != "independent":
            assert variable.unit, f"{variable.name} has no unit"


def test_controller_output_u_depends_exactly_on_the_measurements_and_reference_inputs():
    md = read_model_description(str(packaged("SmcDoController", 2)))
    outputs = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    measured = {"theta", "omega", "sigma", "r", "r_dot", "r_ddot"}
    assert outputs["u"] == outputs["u_demand"] == outputs["u_saturated"] == measured
    # per-mode observers: the estimate the law uses is the active mode's
    assert outputs["f_hat"] == {"sigma"} and outputs["x_hat"] == set()


def test_binary_exports_the_functions_of_both_standards_and_nothing_else(any_archive, tmp_path):
    # the FMI 3.0 archive's Linux binary is this very file (the test below)
    with zipfile.ZipFile(packaged(any_archive, 2)) as zf:
        binary = zf.extract(f"binaries/linux64/{any_archive}.so", tmp_path)
    listing = subprocess.run(
        ["nm", "-D", "--defined-only", binary], capture_output=True, text=True, check=True
    ).stdout
    exported = sorted(line.split()[-1] for line in listing.splitlines() if line.strip())
    assert exported == EXPORTED_FUNCTIONS


def test_binaries_are_the_fmi2_archives_library_one_architecture_each(any_archive):
    model = any_archive
    with zipfile.ZipFile(packaged(model, 2)) as fmi2, zipfile.ZipFile(packaged(model, 3)) as fmi3:
        for platform in set(PACKAGED_PLATFORMS) - FMI3_ONLY:
            extension = PLATFORMS[platform]
            library = fmi2.read(f"binaries/{platform}/{model}.{extension}")
            for folder, architecture in FMI3_FOLDERS[platform].items():
                binary = fmi3.read(f"binaries/{folder}/{model}.{extension}")
                if architecture is None:
                    assert binary == library, folder
                else:
                    thin = macho.read_slice(binary)
                    assert thin.architecture == architecture, folder
                    assert binary == macho.read_universal(library)[architecture].data, folder


def test_the_stated_token_is_the_hash_of_the_description(any_archive):
    with zipfile.ZipFile(packaged(any_archive, 3)) as zf:
        xml = zf.read("modelDescription.xml").decode()
    md = read_model_description(str(packaged(any_archive, 3)))
    assert md.fmiVersion == "3.0"
    assert md.instantiationToken == derived_token(xml)
    fmi2 = read_model_description(str(packaged(any_archive, 2)))
    assert md.instantiationToken != fmi2.guid


def unit(variable):
    """A variable's unit, its own or its declared type's: the FMI 3.0 descriptions state a
    Real's unit through a Float64Type named after it."""
    declared = variable.declaredType
    return variable.unit or (declared.unit if declared is not None else None)


def test_description_lists_the_fmi2_archives_variables_with_fmi3_types(any_archive):
    fmi2 = read_model_description(str(packaged(any_archive, 2)))
    fmi3 = read_model_description(str(packaged(any_archive, 3)))
    assert [(v.name, v.valueReference) for v in fmi3.modelVariables] == [
        (v.name, v.valueReference) for v in fmi2.modelVariables
    ]
    for old, new in zip(fmi2.modelVariables, fmi3.modelVariables, strict=True):
        assert new.type == FMI2_TO_FMI3_TYPES[old.type], old.name
        assert (new.causality, new.variability, new.initial, new.start, unit(new)) == (
            old.causality, old.variability, old.initial, old.start, unit(old)), old.name
    # fmpy reads FMI 3.0's canGetAndSetFMUState and canSerializeFMUState into its FMI 2.0 names
    for capability in ("modelIdentifier", "canHandleVariableCommunicationStepSize",
                       "canGetAndSetFMUstate", "canSerializeFMUstate", "maxOutputDerivativeOrder"):
        assert getattr(fmi3.coSimulation, capability) == getattr(fmi2.coSimulation, capability), capability


def test_every_co_simulation_attribute_is_one_the_fmi3_schema_declares(any_archive):
    # the schema lets any attribute through (xs:anyAttribute), so validation alone would not
    # notice a misspelt capability, which an importer would then read as its default
    schema = ElementTree.parse(Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3InterfaceType.xsd")
    xs = "{http://www.w3.org/2001/XMLSchema}"
    declared = set()
    for complex_type in schema.getroot().iter(f"{xs}complexType"):
        if complex_type.get("name") in {"fmi3InterfaceType", "fmi3CoSimulation"}:
            declared |= {a.get("name") for a in complex_type.iter(f"{xs}attribute")}
    with zipfile.ZipFile(packaged(any_archive, 3)) as zf:
        root = ElementTree.fromstring(zf.read("modelDescription.xml"))
    stated = set(root.find("CoSimulation").attrib)
    assert stated <= declared, stated - declared
    assert {"canGetAndSetFMUState", "canSerializeFMUState"} <= stated


def test_model_structure_names_the_same_variables_as_the_fmi2_archive(any_archive):
    fmi2 = read_model_description(str(packaged(any_archive, 2)))
    fmi3 = read_model_description(str(packaged(any_archive, 3)))

    def named(unknowns):
        return [(u.variable.name, None if u.dependencies is None else [d.name for d in u.dependencies])
                for u in unknowns]

    assert named(fmi3.outputs) == named(fmi2.outputs)
    assert named(fmi3.initialUnknowns) == named(fmi2.initialUnknowns)


@pytest.mark.parametrize("fmi", [2, 3])
def test_documentation_page_names_only_its_own_variables(any_archive, fmi):
    md = read_model_description(str(packaged(any_archive, fmi)))
    parsed = page(any_archive, fmi)
    rows = [row for row in parsed.tables["variables"] if row]
    assert [row[0] for row in rows] == [v.name for v in md.modelVariables]
    assert [row[1] for row in rows] == [str(v.valueReference) for v in md.modelVariables]
    assert md.description in parsed.text
    assert f"FMI {fmi}.0 co-simulation" in parsed.text
    for other in ARCHIVES:
        if other != any_archive:
            # another model's own text would show the page was not written from this description
            description = read_model_description(str(packaged(other, fmi))).description
            assert description not in parsed.text, other


@pytest.mark.parametrize("fmi", [2, 3])
def test_documentation_page_gives_every_enumeration_items_value(any_archive, fmi):
    md = read_model_description(str(packaged(any_archive, fmi)))
    tables = page(any_archive, fmi).tables
    enumerations = [t for t in md.typeDefinitions if t.type == "Enumeration"]
    assert sorted(name for name in tables if name.startswith("enumeration-")) == sorted(
        f"enumeration-{t.name}" for t in enumerations)
    for enumeration in enumerations:
        rows = [row for row in tables[f"enumeration-{enumeration.name}"] if row]
        assert rows == [[item.name, item.value, item.description or ""] for item in enumeration.items]
