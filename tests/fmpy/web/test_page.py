"""The page (web/, built into dist/web/ by scripts/lib.sh's build_web) in a real browser:
Debian's Chromium, headless, driven by Selenium through Debian's chromedriver, the page served
from dist/web/ by a plain static server on 127.0.0.1.

The page runs ClosedLoop from the FMI 3.0 archive's fmi-ls-wasm component. Its measures must
be the linux64 binary's for the same settings, bit for bit, and for the paper's two scenarios
the rms and largest |e| after 2 s of `smc-cosim` (smc_cosim.metrics over the fmpy master's
run of the two FMUs) to the last digit. The page loads nothing but its own files.

`python -m pytest tests/fmpy/web -s` prints the time from clicking run to the plots being
drawn, and writes the screenshot the README shows (docs/images/page.png) when
SMC_WRITE_SCREENSHOT is set."""

import functools
import http.server
import os
import shutil
import threading
from pathlib import Path
from urllib.parse import parse_qs, urlparse

import pytest

from smc_cosim import master, metrics, scenarios

from ..archives import DIST, ROOT
from ..wasm.conftest import numeric, transpiled  # noqa: F401 (the fixture, for the built page's check)
from ..wasm.test_component import closed_loop_on_linux64

PAGE = DIST / "web"
SCREENSHOT = ROOT / "docs" / "images" / "page.png"
MEASURES = ("e_rms", "e_abs_max", "u_variation_per_s")
PAPER = ("paper-with-observer", "paper-without-observer")


def tool(path: str, package: str) -> str:
    if not shutil.which(path):
        pytest.fail(f"{path} is missing: apt-get install {package}")
    return path


@pytest.fixture(scope="module")
def server():
    """dist/web/ over HTTP on 127.0.0.1, at a free port, for the module's tests."""
    if not (PAGE / "index.html").is_file():
        pytest.fail(f"{PAGE}/index.html is missing: scripts/lib.sh's build_web builds it")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *arguments):
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(PAGE)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = tool("/usr/bin/chromium", "chromium")
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,2200",
                     "--disable-dev-shm-usage", "--no-first-run", "--disable-extensions"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service(tool("/usr/bin/chromedriver", "chromium-driver")), options=options)
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def finished(driver, timeout: float = 60) -> str:
    """Waits for the run to end; its state, "done" or "error"."""
    from selenium.webdriver.support.ui import WebDriverWait

    state = WebDriverWait(driver, timeout).until(
        lambda d: d.execute_script("return ['done', 'error'].includes(document.body.dataset.state) "
                                   "&& document.body.dataset.state"))
    return state


def run_with(driver, fields: dict[str, str], selects: dict[str, str] | None = None) -> dict:
    """Fills the form, clicks run, waits; the page's measures (their text), state and times."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    for name, value in (selects or {}).items():
        Select(driver.find_element(By.ID, name)).select_by_value(value)
    for name, value in fields.items():
        element = driver.find_element(By.ID, name)
        driver.execute_script("arguments[0].value = arguments[1]; "
                              "arguments[0].dispatchEvent(new Event('input', {bubbles: true})); "
                              "arguments[0].dispatchEvent(new Event('change', {bubbles: true}));", element, value)
    driver.execute_script("document.body.dataset.state = 'clicked'")
    driver.find_element(By.ID, "run").click()
    state = finished(driver)
    return {
        "state": state,
        "status": driver.find_element(By.ID, "status").text,
        "measures": {m: driver.find_element(By.ID, m).text for m in MEASURES},
        "run_ms": float(driver.execute_script("return document.body.dataset.runMs") or "nan"),
        "simulation_ms": float(driver.execute_script("return document.body.dataset.simulationMs") or "nan"),
    }


def closed_loop_values(name: str) -> dict:
    chosen = scenarios.load()[name]
    values = {f"plant.{k}": v for k, v in chosen.plant.items()}
    values |= {f"controller.{k}": v for k, v in chosen.controller.items()}
    return numeric("ClosedLoop", values)


@pytest.mark.parametrize("name", PAPER)
def test_the_papers_scenario_in_the_browser_gives_the_fmus_and_smc_cosims_metrics(server, browser, name):
    """The page's preset of each design, chosen alone, sets the scenario file's gains."""
    from selenium.webdriver.common.by import By

    browser.get(server)
    assert finished(browser) == "done", "the run on load"
    shown = run_with(browser, {}, {"scenario": name, "switching": "periodic", "reaching_law": "1"})
    assert shown["state"] == "done", shown["status"]
    chosen = scenarios.load()[name]
    for gain, value in chosen.controller.items():
        field = browser.find_element(By.ID, gain)
        entered = field.is_selected() if isinstance(value, bool) else float(field.get_attribute("value"))
        assert entered == value, f"the preset {name} sets {gain} = {entered}, the scenario {value}"
    print(f"\n{name} in Chromium: {shown['run_ms']:.1f} ms from clicking run to the plots drawn, "
          f"{shown['simulation_ms']:.1f} ms of it in the component")
    # the FMU's own measures, on linux64, for the same settings: the same bits
    _, linux64 = closed_loop_on_linux64(closed_loop_values(name))
    assert shown["measures"] == {m: repr(v) for m, v in zip(MEASURES, linux64, strict=True)}
    # smc-cosim's metrics of the paper's run, as metrics.json holds them: every digit
    ours = metrics.metrics(master.run(dict(chosen.plant), dict(chosen.controller), step=chosen.step,
                                      stop=chosen.stop))
    assert shown["measures"]["e_rms"] == repr(ours["rms_e_after_2s"])
    assert shown["measures"]["e_abs_max"] == repr(ours["max_abs_e_after_2s"])
    if name == "paper-with-observer" and os.environ.get("SMC_WRITE_SCREENSHOT"):
        SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
        browser.save_screenshot(str(SCREENSHOT))


def test_settings_the_page_changes_reach_the_fmu_and_travel_in_the_share_link(server, browser):
    """Super-twisting with random switching and a limited actuator: the page's measures are
    the linux64 FMU's for those settings, and the share link, opened afresh, runs them again."""
    from selenium.webdriver.common.by import By

    browser.get(server)
    finished(browser)
    fields = {"st_alpha": "2", "st_beta": "1.3", "u_min": "-3", "u_max": "3", "tau_a": "0.8", "seed": "7"}
    shown = run_with(browser, fields, {"scenario": "paper-with-observer", "switching": "random",
                                       "reaching_law": "5"})
    assert shown["state"] == "done", shown["status"]
    values = closed_loop_values("paper-with-observer") | {
        "controller.reaching_law": 5, "controller.st_alpha": 2.0, "controller.st_beta": 1.3,
        "controller.u_min": -3.0, "controller.u_max": 3.0, "plant.switching_law": 2, "plant.tau_a": 0.8,
        "plant.seed": 7}
    _, linux64 = closed_loop_on_linux64(values)
    assert shown["measures"] == {m: repr(v) for m, v in zip(MEASURES, linux64, strict=True)}
    link = browser.find_element(By.ID, "share").get_attribute("href")
    query = parse_qs(urlparse(link).query)
    assert query["seed"] == ["7"] and query["reaching_law"] == ["5"], link
    browser.get("about:blank")
    browser.get(link)
    assert finished(browser) == "done"
    assert {m: browser.find_element(By.ID, m).text for m in MEASURES} == shown["measures"]


def test_a_value_the_fmu_refuses_shows_its_reason_and_the_page_runs_on(server, browser):
    browser.get(server)
    finished(browser)
    refused = run_with(browser, {"c": "-1"})
    assert refused["state"] == "error"
    assert "controller.c = -1.0 is outside its declared range" in refused["status"], refused["status"]
    again = run_with(browser, {}, {"scenario": "paper-with-observer"})
    assert again["state"] == "done", again["status"]


def test_the_page_loads_only_its_own_files(server, browser):
    """Works offline: every resource it fetched came from the server of dist/web/, and the
    page's own files name no other host."""
    browser.get(server)
    assert finished(browser) == "done"
    fetched = browser.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert fetched, "no resource timing at all"
    assert [url for url in fetched if not url.startswith(server)] == []
    for path in [PAGE / "index.html", PAGE / "style.css", *(PAGE / "src").glob("*.js")]:
        text = path.read_text()
        assert "://" not in text.replace("http://www.w3.org/2000/svg", ""), f"{path} names a host"


def test_the_built_page_holds_the_archives_component(server, transpiled):  # noqa: F811 (the fixture)
    """dist/web/fmu/ is the FMI 3.0 archive's ClosedLoop.wasm transpiled, file for file, with the
    archive's description: not a page left from another build."""
    import zipfile

    from ..archives import archive

    with zipfile.ZipFile(archive("ClosedLoop", 3)) as zf:
        description = zf.read("modelDescription.xml")
    assert (PAGE / "fmu" / "modelDescription.xml").read_bytes() == description
    fresh = transpiled("ClosedLoop").parent
    cores = sorted(p.name for p in fresh.glob("ClosedLoop.core*.wasm"))
    assert cores, "jco wrote no core module"
    for name in [*cores, "ClosedLoop.js"]:
        assert (PAGE / "fmu" / name).read_bytes() == (fresh / name).read_bytes(), name
    assert Path(PAGE / "vendor" / "uPlot.iife.min.js").is_file()
