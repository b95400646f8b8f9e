"""Regenerate the figures under docs/figures: the maps, the pair charts, the machine charts
and screenshots of the HTML reports (headless Chromium through selenium).

    PYTHONPATH=. python tools/make_figures.py
"""

import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIG = ROOT / "docs" / "figures"
sys.path.insert(0, str(ROOT))

from mdsel.case import load_case  # noqa: E402
from mdsel.cli import main  # noqa: E402
from mdsel.report.figures import pair_figures  # noqa: E402
from mdsel.select.curves import pair_curves  # noqa: E402

AXIS_MAPS = ["winch_phase_2000", "winch_phase_3000", "winch_elau_forced"]
PAIRS = [  # (case, motor, reducer, axis, file stem)
    ("winch_phase_2000", "M2", "R6", None, "winch_M2_R6"),
    ("ima", "SH-07060020", "8GP40-060hh005", "A2", "ima_A2_SH-07060020_8GP40-060hh005"),
]


def run(*argv) -> None:
    code = main([str(a) for a in argv])
    if code:
        raise SystemExit(f"mdsel {' '.join(map(str, argv))} exited {code}")


def screenshot(html: Path, png: Path, width: int, max_height: int = 4000) -> None:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    opts = Options()
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars"):
        opts.add_argument(a)
    d = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=opts)
    try:
        d.set_window_size(width, 900)
        d.get(html.as_uri())
        d.set_window_size(
            width, min(d.execute_script("return document.body.scrollHeight"), max_height)
        )
        d.save_screenshot(str(png))
    finally:
        d.quit()


def screenshots(tmp: Path) -> None:
    """The HTML reports in Chromium: the axis report (desktop, phone), the first screen of
    the Yaskawa and IMA reports (the answer box) and the IMA machine report."""
    html = tmp / "axis.html"
    run("axis", ROOT / "cases" / "winch_phase_2000.yaml", "--html", html, "--chart", "M7+R6")
    screenshot(html, FIG / "report_axis_desktop.png", 1100)
    screenshot(html, FIG / "report_axis_phone.png", 390, 2600)
    yask = tmp / "yaskawa.html"
    run("axis", ROOT / "cases" / "yaskawa_ballscrew_feed.yaml", "--html", yask)
    screenshot(yask, FIG / "report_yaskawa_first_page.png", 1100, 1400)
    screenshot(yask, FIG / "report_yaskawa_phone.png", 390, 1600)
    if not (tmp / "ima").exists():
        run("machine", ROOT / "cases" / "ima.yaml", "--out", tmp / "ima")
    screenshot(tmp / "ima" / "report.html", FIG / "report_ima_first_page.png", 1100, 1800)
    screenshot(tmp / "ima" / "report.html", FIG / "report_machine_desktop.png", 1100, 5000)


def main_() -> None:
    FIG.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix="mdsel-figures-"))
    try:
        if "--screenshots" in sys.argv:  # only the HTML screenshots
            screenshots(tmp)
            return
        for stem in AXIS_MAPS:
            # mdsel replaces only PNGs it marked: draw into the scratch folder, then copy
            run("axis", ROOT / "cases" / f"{stem}.yaml", "--plot", tmp / f"{stem}.png")
            shutil.copy(tmp / f"{stem}.png", FIG / f"{stem}.png")
        for case, motor, reducer, axis, stem in PAIRS:
            case_ = load_case(ROOT / "cases" / f"{case}.yaml")
            figs = pair_figures(pair_curves(case_.axis_problem(axis), motor, reducer))
            for fid, _, png in figs:
                kind = "torque_speed" if fid.startswith("torque-speed") else "cycle"
                (FIG / f"{kind}_{stem}.png").write_bytes(png)
        for case in ("ima", "ima_br"):
            out = tmp / case
            run("machine", ROOT / "cases" / f"{case}.yaml", "--out", out)
            for p in out.glob("map_*.png"):
                shutil.copy(p, FIG / f"{case}_{p.name[len('map_') :]}")
            shutil.copy(out / "tradeoff.png", FIG / f"tradeoff_{case}.png")
            shutil.copy(out / "pareto.png", FIG / f"pareto_{case}.png")
        screenshots(tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"wrote {FIG}")


if __name__ == "__main__":
    main_()
