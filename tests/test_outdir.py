"""mdsel/outdir.py: ``--out`` and ``--plot`` never destroy anything (issue 11).

The data-loss findings run the real command in a subprocess: ``--out d`` where d holds the
user's thesis.tex, ``--out .``, SIGTERM while the bundle is written, four concurrent runs
on one folder. The rest call the module directly.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mdsel import outdir
from mdsel.exceptions import OutputError

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "tests" / "data" / "out" / "machine_small.yaml"
ENV = {**{k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"}, "PYTHONPATH": str(ROOT)}


def mdsel(*argv, cwd, **kw):
    return subprocess.Popen(
        [sys.executable, "-m", "mdsel.cli", *map(str, argv)],
        cwd=cwd,
        env=ENV,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


def leftovers(folder: Path) -> list[str]:
    return [p.name for p in folder.iterdir() if ".mdsel-" in p.name or ".old-" in p.name]


def test_out_never_touches_a_folder_mdsel_did_not_make(tmp_path):
    d = tmp_path / "d"
    d.mkdir()
    (d / "thesis.tex").write_text("keep")
    (tmp_path / "notes.txt").write_text("keep too")
    runs = [mdsel("machine", SMALL, "--out", out, cwd=tmp_path) for out in ("d", ".")]
    for p in runs:
        out, err = p.communicate(timeout=120)
        assert p.returncode == 8 and out == ""
        assert err.count("\n") == 1 and "was not made by mdsel" in err
    assert (d / "thesis.tex").read_text() == "keep"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d", "notes.txt"]


def test_sigterm_while_writing_leaves_nothing_behind(tmp_path):
    # the bundle stays half written for a minute, so the signal always lands mid-write
    slow = (
        "import sys, time\nimport mdsel.outdir as o\nw = o.write_folder\n"
        "o.write_folder = lambda out, fill, command='': "
        "w(out, lambda tmp: (fill(tmp), time.sleep(60)), command)\n"
        "from mdsel.cli import main\n"
        f"sys.exit(main(['machine', {str(SMALL)!r}, '--out', 'bundle']))\n"
    )
    p = subprocess.Popen(
        [sys.executable, "-c", slow],
        cwd=tmp_path,
        env=ENV,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not leftovers(tmp_path) and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    assert leftovers(tmp_path), "the run ended before its temporary folder was seen"
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 143 and err == "mdsel: terminated\n"
    assert list(tmp_path.iterdir()) == []


def test_four_concurrent_runs_on_one_folder(tmp_path):
    runs = [mdsel("machine", SMALL, "--out", "same", cwd=tmp_path) for _ in range(4)]
    for p in runs:
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
    assert leftovers(tmp_path) == [] and [p.name for p in tmp_path.iterdir()] == ["same"]
    manifest = json.loads((tmp_path / "same" / outdir.MANIFEST).read_text())
    assert sorted(p.name for p in (tmp_path / "same").iterdir()) == sorted(
        [*(f["name"] for f in manifest["files"]), outdir.MANIFEST]
    )


WRITER = """
import sys
from pathlib import Path
from mdsel import outdir
for k in range(12):
    outdir.write_folder(Path(sys.argv[1]), lambda b: b.write("k.txt", str(k)))
"""


def test_many_concurrent_writers_through_the_api(tmp_path):
    out = tmp_path / "b"
    runs = [
        subprocess.Popen([sys.executable, "-c", WRITER, str(out)], env=ENV, stderr=subprocess.PIPE)
        for _ in range(4)
    ]
    for p in runs:
        _, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["k.txt", outdir.MANIFEST]
    assert leftovers(tmp_path) == []


def test_an_older_bundle_is_replaced_and_a_failed_fill_keeps_it(tmp_path):
    out = tmp_path / "b"
    outdir.write_folder(out, lambda b: b.write("a.txt", "1"))
    outdir.write_folder(out, lambda b: b.write("b.txt", "2"))
    assert sorted(p.name for p in out.iterdir()) == ["b.txt", outdir.MANIFEST]

    def boom(bundle):
        bundle.write("c.txt", "3")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        outdir.write_folder(out, boom)
    assert (out / "b.txt").read_text() == "2" and leftovers(tmp_path) == []


@pytest.mark.parametrize(
    ("target", "message"),
    [
        ("file", "exists and is a file, not a folder"),
        ("file/sub", "is a file, not a folder"),
        ("missing/sub", "does not exist; create it first"),
        ("user", "was not made by mdsel"),
        ("tampered", "holds 'mine.txt', which mdsel did not write there"),
    ],
)
def test_refused_folders(tmp_path, target, message):
    (tmp_path / "file").write_text("keep")
    (tmp_path / "user").mkdir()
    outdir.write_folder(tmp_path / "tampered", lambda tmp: None)
    (tmp_path / "tampered" / "mine.txt").write_text("keep")
    with pytest.raises(OutputError, match=message):
        outdir.check_folder(tmp_path / target)
    assert (tmp_path / "file").read_text() == "keep"
    assert (tmp_path / "tampered" / "mine.txt").read_text() == "keep"


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        with pytest.raises(OutputError, match="is not writable"):
            outdir.check_folder(ro / "out")
        with pytest.raises(OutputError, match="is not writable"):
            outdir.check_plot(ro / "map.png")
    finally:
        ro.chmod(0o700)


PNG = (  # a 1x1 PNG
    b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02\x00\x00\x00"
    b"\x90wS\xde\x00\x00\x00\x0cIDATx\x9cc\xf8\xff\xff?\x00\x05\xfe\x02\xfe\xa7\x35\x81\x84"
    b"\x00\x00\x00\x00IEND\xaeB`\x82"
)


def test_plot_paths(tmp_path):
    for bad, message in [
        ("x.nothing", "ending in .png, not '.nothing'"),
        ("noext", "ending in .png, not 'none'"),
        ("missing/m.png", "does not exist"),
    ]:
        with pytest.raises(OutputError, match=message):
            outdir.check_plot(tmp_path / bad)
    (tmp_path / "dir.png").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        outdir.check_plot(tmp_path / "dir.png")
    mine = tmp_path / "photo.png"
    mine.write_bytes(PNG)  # a user's PNG is not replaced
    with pytest.raises(OutputError, match="was not written by mdsel"):
        outdir.write_png(mine, PNG)
    assert mine.read_bytes() == PNG
    ours = tmp_path / "map.png"
    outdir.write_png(ours, PNG)
    outdir.write_png(ours, PNG)  # mdsel's own map is replaced
    assert outdir.png_is_ours(ours) and not outdir.png_is_ours(mine)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.png", "map.png", "photo.png"]


def test_marked_png_is_still_a_valid_png():
    import io

    import matplotlib.image as mpimg

    img = mpimg.imread(io.BytesIO(outdir.mark_png(PNG)), format="png")
    assert img.shape[:2] == (1, 1)


PAGE = f"<!doctype html><html><head>{outdir.HTML_MARK}<title>r</title></head></html>"


def test_html_paths(tmp_path):
    for bad, message in [
        ("r.txt", "ending in .html, not '.txt'"),
        ("missing/r.html", "does not exist"),
    ]:
        with pytest.raises(OutputError, match=message):
            outdir.check_html(tmp_path / bad)
    (tmp_path / "dir.html").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        outdir.check_html(tmp_path / "dir.html")
    mine = tmp_path / "notes.html"
    mine.write_text("<html>my notes</html>")  # a user's page is not replaced
    with pytest.raises(OutputError, match="was not written by mdsel"):
        outdir.write_html(mine, PAGE)
    assert mine.read_text() == "<html>my notes</html>"
    ours = tmp_path / "report.htm"
    outdir.write_html(ours, PAGE)
    outdir.write_html(ours, PAGE.replace("<title>r", "<title>again"))  # mdsel's own page
    assert "again" in ours.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.html", "notes.html", "report.htm"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    ours = tmp_path / "report.html"
    outdir.write_html(ours, PAGE)

    def broken(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(outdir.os, "replace", broken)
    with pytest.raises(OSError):
        outdir.write_html(ours, PAGE.replace("<title>r", "<title>new"))
    assert ours.read_bytes() == outdir.sign_html(PAGE)
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


def test_axis_html_refuses_a_users_page_before_any_work(tmp_path):
    page = tmp_path / "report.html"
    page.write_text("<html>mine</html>")
    p = mdsel("axis", ROOT / "cases" / "winch_phase_2000.yaml", "--html", page, cwd=tmp_path)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 8 and out == "" and err.count("\n") == 1
    assert "was not written by mdsel" in err and page.read_text() == "<html>mine</html>"


def test_a_bundle_takes_plain_names_once(tmp_path):
    """Issue 18: every file of a bundle goes through outdir's Bundle, by a plain name."""
    seen = []

    def fill(bundle):
        bundle.write("a.txt", "1")
        bundle.write("b.bin", b"\x00\x01")
        for bad in ("../x", "d/e", ".hidden", "a.txt", outdir.MANIFEST):
            with pytest.raises(ValueError):
                bundle.write(bad, "no")
        seen.extend(bundle.names)

    out = outdir.write_folder(tmp_path / "out", fill)
    assert seen == ["a.txt", "b.bin"]
    assert (out / "b.bin").read_bytes() == b"\x00\x01"
    assert sorted(p.name for p in out.iterdir()) == ["a.txt", "b.bin", outdir.MANIFEST]
