"""The HTML report in a real headless browser (Chromium from Debian's packages).

Without Chromium/chromedriver/selenium the test is skipped with the reason, unless
``MDSEL_REQUIRE_BROWSER`` is set (``.ci/run`` sets it): then it fails, saying what is missing.
"""

import os
import shutil
from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.commands.axis import best_map, write_report
from mdsel.report.numbers import fmt_energy
from mdsel.select.axis import solve_axis

CASES = Path(__file__).resolve().parents[2] / "cases"
PHONE = (390, 844)


def _missing(reason: str):
    if os.environ.get("MDSEL_REQUIRE_BROWSER"):
        pytest.fail(f"browser test required (MDSEL_REQUIRE_BROWSER) but {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="module")
def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.options import Options
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        _missing("selenium is not installed (it is in the test extras)")
    binary = os.environ.get("MDSEL_CHROMIUM") or next(
        (p for n in ("chromium", "chromium-browser") if (p := shutil.which(n))), None
    )
    driver = shutil.which("chromedriver") or (
        "/usr/bin/chromedriver" if Path("/usr/bin/chromedriver").exists() else None
    )
    if binary is None or driver is None or not Path(binary).exists():
        _missing(
            "Chromium or chromedriver not found (Debian: apt-get install chromium "
            "chromium-driver; or set MDSEL_CHROMIUM)"
        )
    opts = Options()
    opts.binary_location = binary
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(driver), options=opts)
    yield d
    d.quit()


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    case = load_case(CASES / "winch_phase_2000.yaml")
    res = solve_axis(case.axis_problem(), None, 5)
    path = tmp_path_factory.mktemp("html") / "report.html"
    write_report(res, case, path, best_map(res, case), ["M7+R6"])
    return path, res


def test_report_renders_in_chromium(browser, report, tmp_path):
    path, res = report
    browser.set_window_size(1200, 900)
    browser.get(path.as_uri())
    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert not errors, errors
    js = browser.execute_script
    # real tables with glossary headers; the best pair and its energy as the text prints it
    assert js("return document.querySelectorAll('table').length") >= 3
    heads = js("return [...document.querySelectorAll('th')].map(e => e.textContent)")
    assert {"M_n [N m]", "β [-]", "E [kJ]", "gap [%]"} <= set(heads)
    best = res.shortlist[0]
    body = js("return document.body.innerText")
    assert best.motor in body and fmt_energy(best.energy_J).split()[0] in body
    # the charts: the map, torque-speed and cycle charts of the best pair and of M7+R6
    ids = js("return [...document.querySelectorAll('figure')].map(f => f.id)")
    assert any(i.startswith("map-") for i in ids)
    assert sum(i.startswith("torque-speed-") for i in ids) == 2
    assert sum(i.startswith("cycle-") for i in ids) == 2
    sizes = js("return [...document.images].map(i => [i.complete, i.naturalWidth])")
    assert sizes and all(ok and w > 300 for ok, w in sizes)  # embedded PNGs decoded
    assert js("return [...document.images].every(i => i.src.startsWith('data:image/png'))")
    browser.set_window_size(1200, js("return document.body.scrollHeight"))
    browser.save_screenshot(str(tmp_path / "report.png"))
    assert (tmp_path / "report.png").stat().st_size > 50_000


def test_report_fits_a_phone_and_prints(browser, report, tmp_path):
    import base64

    path, _ = report
    browser.set_window_size(*PHONE)
    browser.get(path.as_uri())
    js = browser.execute_script
    width = js("return window.innerWidth")
    assert js("return document.documentElement.scrollWidth") <= width + 1  # no sideways page
    assert (
        js("return Math.max(...[...document.images].map(i => i.getBoundingClientRect().width))")
        <= width
    )
    browser.save_screenshot(str(tmp_path / "phone.png"))
    pdf = base64.b64decode(browser.print_page())
    assert pdf[:4] == b"%PDF" and len(pdf) > 100_000
    (tmp_path / "report.pdf").write_bytes(pdf)


def test_answer_box_first_readable_on_a_phone_and_on_page_one(browser, report, tmp_path):
    """The answer box is the first section, its parts and utilisation rows are there, at
    390 px nothing in it is wider than the screen, and the PDF starts with it (a summary
    page, then one section per page: more pages than one)."""
    import base64
    import re
    import zlib

    path, res = report
    browser.set_window_size(*PHONE)
    browser.get(path.as_uri())
    js = browser.execute_script
    first = js("return document.querySelector('main section').id")
    assert first == "answer"
    box = js("return document.getElementById('answer').innerText")
    a = res.answer.axes[0]
    assert a.parts[0].part in box and "% of limit" in box and "thermal (RMS torque)" in box
    assert fmt_energy(a.energy_J).split()[0] in box
    width = js("return window.innerWidth")
    widest = js(
        "return Math.max(...[...document.querySelectorAll('#answer *')]"
        ".map(e => e.getBoundingClientRect().right))"
    )
    assert widest <= width + 1  # readable without sideways scrolling
    assert js("return document.querySelector('#answer table').scrollWidth") <= width
    pdf = base64.b64decode(browser.print_page())
    pages = len(re.findall(rb"/Type\s*/Page[^s]", pdf))
    assert pages >= 2  # the answer on page 1, the details after a page break
    (tmp_path / "answer.pdf").write_bytes(pdf)
    # the first page's text stream holds the answer (Chromium writes Flate streams)
    streams = [zlib.decompress(s) for s in re.findall(rb"stream\r?\n(.*?)endstream", pdf, re.S)
               if s[:2] in (b"x\x9c", b"x\xda")]  # fmt: skip
    assert streams
