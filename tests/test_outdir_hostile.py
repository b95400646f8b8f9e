"""mdsel/outdir.py against a hostile user (issue 23): mdsel only removes what it can
prove it wrote.

The four data-loss findings run the real command in a subprocess (``catalog import-mgdb
--out``, the fastest command that writes a bundle, and ``machine --out``/``axis --html``):
a hand-written manifest listing the user's thesis.tex; a user's page carrying mdsel's
marker text; SIGTERM between the swap's steps while a second thread runs; SIGKILL in the
same window and while filling, then a rerun. The swap is run both ways: the atomic
exchange (``renameat2``) and the two-rename fallback (``_USE_EXCHANGE = False``). The
window is widened by a pause injected into ``outdir._mid_swap``.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import socket
import stat
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

import pytest

from mdsel import outdir
from mdsel.exceptions import OutputError

ROOT = Path(__file__).resolve().parents[1]
MGDB = ROOT / "tests" / "data" / "mgdb_small"
SMALL = ROOT / "tests" / "data" / "out" / "machine_small.yaml"
ENV = {**{k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"}, "PYTHONPATH": str(ROOT)}
IMPORT = ["catalog", "import-mgdb", str(MGDB), "--out", "bundle"]


def cli(argv, cwd, inject: str = "", **kw) -> subprocess.Popen:
    """``mdsel argv`` in a real process, after the Python code ``inject``."""
    args = [str(a) for a in argv]
    code = f"{inject}\nimport sys\nfrom mdsel.cli import main\nsys.exit(main({args!r}))\n"
    return subprocess.Popen(
        [sys.executable, "-c", code],
        cwd=cwd,
        env=ENV,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


def finish(p: subprocess.Popen, timeout: float = 300) -> tuple[int, str, str]:
    out, err = p.communicate(timeout=timeout)
    return p.returncode, out, err


def kill(p: subprocess.Popen) -> None:
    """SIGKILL: no handler runs, nothing is cleaned up."""
    p.kill()
    p.communicate(timeout=60)


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if ".mdsel-" in p.name or ".old-" in p.name)


def wait_for(path: Path, p: subprocess.Popen, timeout: float = 300) -> None:
    deadline = time.monotonic() + timeout
    while not path.exists() and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    assert path.exists(), f"the run ended before {path.name} appeared: {p.communicate()}"


def sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


# -- 1. forged manifests -----------------------------------------------------------------


def forged(folder: Path, files) -> None:
    folder.mkdir()
    (folder / "thesis.tex").write_text("my thesis")
    manifest = {"written_by": "mdsel", "command": "machine", "files": files}
    (folder / outdir.MANIFEST).write_text(json.dumps(manifest))


@pytest.mark.parametrize(
    ("files", "message"),
    [
        (["thesis.tex"], "names without content hashes"),  # the manifest of issue 23, by hand
        ("thesis.tex and more", "is not a list of {name, sha256} entries"),  # a substring
        ([{"name": "thesis.tex", "sha256": "0" * 64}], "changed since mdsel wrote it"),
        ([{"name": "thesis.tex"}], "without its content hash"),
        ([{"name": "thesis.tex", "sha256": "x" * 64}], "without its content hash"),
        ([{"name": "../thesis.tex", "sha256": sha("my thesis")}], "not a plain file name"),
        ([{"name": "a/b", "sha256": sha("")}], "not a plain file name"),
        ([{"name": "..", "sha256": sha("")}], "not a plain file name"),
        ([{"name": "a\0b", "sha256": sha("")}], "not a plain file name"),
        ([], "holds 'thesis.tex', which mdsel did not write there"),
    ],
    ids=[
        "names",
        "string",
        "wrong_hash",
        "no_hash",
        "bad_hex",
        "dotdot",
        "slash",
        "up",
        "nul",
        "unlisted",
    ],
)
def test_a_forged_manifest_is_refused(tmp_path, files, message):
    forged(tmp_path / "d", files)
    with pytest.raises(OutputError, match=message):
        outdir.check_folder(tmp_path / "d")
    assert (tmp_path / "d" / "thesis.tex").read_text() == "my thesis"


def test_a_manifest_that_is_not_a_plain_json_file_is_refused(tmp_path):
    d = tmp_path / "d"
    outdir.write_folder(d, lambda b: b.write("a.txt", "1"))
    real = (d / outdir.MANIFEST).read_text()
    for bad, message in [
        ("not json {", "is not valid JSON"),
        (json.dumps({"written_by": "someone", "files": []}), "is not mdsel's"),
        (" " * (outdir.MAX_MANIFEST_BYTES + 1), "is larger than"),
    ]:
        (d / outdir.MANIFEST).write_text(bad)
        with pytest.raises(OutputError, match=message):
            outdir.check_folder(d)
    (d / outdir.MANIFEST).unlink()
    os.mkfifo(d / outdir.MANIFEST)  # never opened for a blocking read
    with pytest.raises(OutputError, match=r"no mdsel-manifest\.json"):
        outdir.check_folder(d)
    (d / outdir.MANIFEST).unlink()
    (d / outdir.MANIFEST).write_text(real)
    (d / "a.txt").write_text("edited by the user")
    with pytest.raises(OutputError, match=r"'a\.txt', which changed since mdsel wrote it"):
        outdir.check_folder(d)
    (d / "a.txt").unlink()
    with pytest.raises(OutputError, match=r"lacks 'a\.txt'"):
        outdir.check_folder(d)
    (d / "a.txt").write_text("1")
    (d / "sub").mkdir()
    with pytest.raises(OutputError, match="holds 'sub'"):
        outdir.check_folder(d)
    (d / "sub").rmdir()
    assert outdir.check_folder(d) == d  # intact again: mdsel's


@pytest.mark.parametrize("command", ["import-mgdb", "machine"])
def test_a_hand_written_manifest_never_deletes_the_users_file(tmp_path, command):
    """Issue 23, data loss 1: thesis.tex and a hand-written manifest that lists it."""
    forged(tmp_path / "d", ["thesis.tex"])
    (tmp_path / "e").mkdir()  # the manifest of the issue whose "files" is a string
    (tmp_path / "e" / "results.xlsx").write_text("mine")
    (tmp_path / "e" / outdir.MANIFEST).write_text(
        json.dumps({"written_by": "mdsel", "files": "results.xlsx and more"})
    )
    argv = IMPORT[:-1] if command == "import-mgdb" else ["machine", str(SMALL), "--out"]
    for out in ("d", "e"):
        code, stdout, err = finish(cli([*argv, out], tmp_path))
        assert (code, stdout) == (8, "") and err.count("\n") == 1, err
        assert err.startswith("mdsel: error: ") and "mdsel never deletes your files" in err
    assert (tmp_path / "d" / "thesis.tex").read_text() == "my thesis"
    assert (tmp_path / "e" / "results.xlsx").read_text() == "mine"
    assert leftovers(tmp_path) == []


def test_an_older_bundle_is_removed_file_by_file(tmp_path):
    out = tmp_path / "b"
    outdir.write_folder(out, lambda b: b.write("a.txt", "1"))
    listed, why = outdir.verify(out)
    assert why is None and listed == {"a.txt": sha("1")}
    outdir.write_folder(out, lambda b: b.write("b.txt", "2"))
    assert sorted(os.listdir(out)) == ["b.txt", outdir.MANIFEST] and leftovers(tmp_path) == []


# -- 2. pages and images: an exact, anchored signature -----------------------------------

PAGE = f"<!doctype html><html><head>{outdir.HTML_MARK}<title>r</title></head></html>"


def test_a_users_page_with_the_marker_text_is_not_replaced(tmp_path):
    """Issue 23, data loss 2: the old check was a substring of the first 4 kB."""
    signature = outdir.sign_html(PAGE).decode().split("\n")[0]
    users = {
        "comment.html": f"<html><!-- {outdir.HTML_MARK} --><p>my notes</p></html>",
        "second_line.html": f"<p>my notes</p>\n{signature}\n{PAGE}",
        "wrong_hash.html": f"{signature}\n<p>my notes</p>",
        "edited.html": outdir.sign_html(PAGE).decode().replace("<title>r", "<title>mine"),
        "no_newline.html": signature,
    }
    for name, text in users.items():
        (tmp_path / name).write_text(text)
        assert not outdir.html_is_ours(tmp_path / name), name
        with pytest.raises(OutputError, match="was not written by mdsel"):
            outdir.write_html(tmp_path / name, PAGE)
        assert (tmp_path / name).read_text() == text
    outdir.write_html(tmp_path / "ours.html", PAGE)
    assert outdir.html_is_ours(tmp_path / "ours.html")
    outdir.write_html(tmp_path / "ours.html", PAGE.replace("<title>r", "<title>again"))
    assert "again" in (tmp_path / "ours.html").read_text()


def test_axis_html_keeps_a_users_page_with_the_marker(tmp_path):
    page = tmp_path / "mynotes.html"
    text = f"<html><head>{outdir.HTML_MARK}</head><body>my notes</body></html>"
    page.write_text(text)
    code, out, err = finish(cli(["axis", str(SMALL), "--axis", "a1", "--html", page], tmp_path))
    assert (code, out) == (8, "") and err.count("\n") == 1 and "not written by mdsel" in err
    assert page.read_text() == text


PNG = (  # a 1x1 PNG
    b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02\x00\x00\x00"
    b"\x90wS\xde\x00\x00\x00\x0cIDATx\x9cc\xf8\xff\xff?\x00\x05\xfe\x02\xfe\xa7\x35\x81\x84"
    b"\x00\x00\x00\x00IEND\xaeB`\x82"
)


def chunk(body: bytes) -> bytes:
    """A PNG chunk (type and data ``body``) with its length and a valid CRC."""
    return struct.pack(">I", len(body) - 4) + body + struct.pack(">I", zlib.crc32(body))


def flip(data: bytes, i: int) -> bytes:
    return data[:i] + bytes([data[i] ^ 1]) + data[i + 1 :]


def test_an_image_is_mdsels_only_by_its_exact_chunk(tmp_path):
    ours = outdir.mark_png(PNG)
    mark = ours[33 : 33 + len(ours) - len(PNG)]
    wrong = chunk(b"tEXtmdsel\x00sha256=" + hashlib.sha256(b"another image").hexdigest().encode())
    users = {
        "old_mark.png": PNG[:33] + chunk(b"tEXtComment\x00written by mdsel") + PNG[33:],
        "chunk_later.png": PNG[:-12] + mark + PNG[-12:],  # the chunk, but not after IHDR
        "data_changed.png": flip(ours, len(ours) - 13),
        "bad_crc.png": flip(ours, 33 + len(mark) - 1),
        "wrong_hash.png": PNG[:33] + wrong + PNG[33:],
        "truncated.png": ours[: 33 + len(mark) // 2],
    }
    for name, data in users.items():
        (tmp_path / name).write_bytes(data)
        assert not outdir.png_is_ours(tmp_path / name), name
        with pytest.raises(OutputError, match="was not written by mdsel"):
            outdir.write_png(tmp_path / name, PNG)
        assert (tmp_path / name).read_bytes() == data
    outdir.write_png(tmp_path / "map.png", PNG)
    assert outdir.png_is_ours(tmp_path / "map.png")
    outdir.write_png(tmp_path / "map.png", PNG)  # replaced: it is mdsel's


# -- 3 and 4. the swap: SIGTERM and SIGKILL in its window, then a rerun ------------------

PAUSE = """
import threading, time
from pathlib import Path
import mdsel.outdir as o
o._USE_EXCHANGE = {exchange}
def pause(stage):
    # a second thread that blocks no signal, as a library's worker would
    threading.Thread(target=time.sleep, args=(30,), daemon=True).start()
    Path("paused").write_text(stage)
    time.sleep({seconds})
o._mid_swap = pause
"""

SLOW_FILL = """
import time
import zlib
from pathlib import Path
import mdsel.outdir as o
_write_folder = o.write_folder
def write_folder(out, fill, command=''):
    def slow(tmp):
        fill(tmp)
        Path("filling").write_text("")
        time.sleep(60)
    return _write_folder(out, slow, command)
o.write_folder = write_folder
"""


def first_bundle(tmp_path: Path) -> dict[str, str]:
    assert finish(cli(IMPORT, tmp_path))[0] == 0
    listed, why = outdir.verify(tmp_path / "bundle")
    assert why is None
    return listed


def assert_complete(bundle: Path) -> None:
    listed, why = outdir.verify(bundle)
    assert why is None and listed, why


@pytest.mark.parametrize("exchange", [True, False], ids=["exchange", "two_renames"])
def test_sigterm_in_the_swap_window_leaves_a_complete_bundle(tmp_path, exchange):
    """Issue 23, data loss 3: SIGTERM between the swap's steps, a second thread running."""
    first_bundle(tmp_path)
    p = cli(IMPORT, tmp_path, PAUSE.format(exchange=exchange, seconds=3))
    wait_for(tmp_path / "paused", p)
    p.send_signal(signal.SIGTERM)
    code, out, err = finish(p)
    assert (code, out, err) == (143, "", "mdsel: terminated\n")
    assert_complete(tmp_path / "bundle")
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("exchange", [True, False], ids=["exchange", "two_renames"])
def test_sigkill_in_the_swap_window_is_recovered_by_the_next_run(tmp_path, exchange):
    """Issue 23, data loss 4: SIGKILL in the same window; the rerun restores or cleans."""
    before = first_bundle(tmp_path)

    def killed_mid_swap() -> list[str]:
        (tmp_path / "paused").unlink(missing_ok=True)
        p = cli(IMPORT, tmp_path, PAUSE.format(exchange=exchange, seconds=60))
        wait_for(tmp_path / "paused", p)
        kill(p)
        return leftovers(tmp_path)

    left = killed_mid_swap()
    if exchange:  # no instant without a bundle: the new one in place, the old one aside
        assert (tmp_path / "paused").read_text() == "exchanged" and len(left) == 1
        assert_complete(tmp_path / "bundle")
        said = ["removed .bundle.mdsel-"]
    else:  # the bundle is missing (moved aside), the new one not yet in: put it back
        assert (tmp_path / "paused").read_text() == "moved-aside"
        assert not (tmp_path / "bundle").exists() and [n[:12] for n in left] == [
            ".bundle.mdse",
            ".bundle.old-",
        ]
        outdir.recover(tmp_path / "bundle")
        assert outdir.verify(tmp_path / "bundle") == (before, None)
        assert leftovers(tmp_path) == []
        killed_mid_swap()
        said = ["a complete bundle left by a stopped run", "restored"]
    code, _, err = finish(cli(IMPORT, tmp_path))
    assert code == 0 and err.count("\n") == len(said), err
    assert all(line.startswith("mdsel: note: ") for line in err.splitlines())
    assert all(s in err for s in said), err
    assert_complete(tmp_path / "bundle")
    assert leftovers(tmp_path) == []


def test_sigkill_while_filling_is_cleaned_by_the_next_run(tmp_path):
    """Issue 23, data loss 4: SIGKILL while filling left a .bundle.mdsel-* for good."""
    first_bundle(tmp_path)
    p = cli(IMPORT, tmp_path, SLOW_FILL)
    wait_for(tmp_path / "filling", p)
    kill(p)
    (half,) = leftovers(tmp_path)
    assert (tmp_path / half / outdir.BUILDING).is_file()
    code, _, err = finish(cli(IMPORT, tmp_path))
    assert code == 0 and f"removed {half}: a half-written bundle" in err and err.count("\n") == 1
    assert leftovers(tmp_path) == []
    assert_complete(tmp_path / "bundle")


def test_a_live_runs_folder_is_never_recovered(tmp_path):
    p = cli(IMPORT, tmp_path, SLOW_FILL)
    wait_for(tmp_path / "filling", p)
    try:
        (half,) = leftovers(tmp_path)
        outdir.recover(tmp_path / "bundle")  # the run holds a lock on its folder
        assert leftovers(tmp_path) == [half]
    finally:
        kill(p)


def test_leftovers_mdsel_cannot_prove_are_left_in_place(tmp_path, capsys):
    first_bundle(tmp_path)
    fake = tmp_path / ".bundle.mdsel-abcdefgh"  # a folder that only looks like a temporary
    fake.mkdir()
    (fake / "thesis.tex").write_text("mine")
    (fake / outdir.BUILDING).write_text("mdsel is building this folder (device 1, inode 2)\n")
    old = tmp_path / ".bundle.old-abcdefgh" / "bundle"  # an old bundle, aside, changed
    old.mkdir(parents=True)
    (old / "notes.txt").write_text("mine too")
    outdir.check_folder(tmp_path / "bundle")
    err = capsys.readouterr().err
    assert err.count("mdsel: note: left ") == 2 and "cannot prove it wrote it" in err
    assert (fake / "thesis.tex").read_text() == "mine" and (old / "notes.txt").is_file()


def test_an_old_version_leftover_bundle_is_restored(tmp_path, capsys):
    """What main at fa9360a left after SIGKILL between its renames: .bundle.old-*/bundle
    with a manifest without hashes, and no bundle. Restored; then, unprovable, kept."""
    old = tmp_path / ".bundle.old-k2j4h5g6" / "bundle"
    old.mkdir(parents=True)
    (old / "machine.json").write_text("{}")
    (old / outdir.MANIFEST).write_text(json.dumps({"written_by": "mdsel", "files": ["x"]}))
    with pytest.raises(OutputError, match="by an mdsel older than issue 23"):
        outdir.check_folder(tmp_path / "bundle")
    assert "restored" in capsys.readouterr().err
    assert (tmp_path / "bundle" / "machine.json").read_text() == "{}"
    assert leftovers(tmp_path) == []


# -- output targets, checked before any work ---------------------------------------------


def special_files(tmp_path: Path) -> dict[str, str]:
    """FIFO, socket (and, as root, a device) named like outputs: what each is called."""
    os.mkfifo(tmp_path / "fifo.html")
    os.mkfifo(tmp_path / "fifo.png")
    os.mkfifo(tmp_path / "fifo")
    made = {"fifo.html": "a FIFO", "fifo.png": "a FIFO", "fifo": "a FIFO"}
    s = socket.socket(socket.AF_UNIX)
    s.bind(str(tmp_path / "sock.png"))
    s.close()
    made["sock.png"] = "a socket"
    if os.geteuid() == 0:
        os.mknod(tmp_path / "dev.html", stat.S_IFCHR | 0o600, os.makedev(1, 3))
        made["dev.html"] = "a device"
    (tmp_path / "link.html").symlink_to("fifo.html")
    made["link.html"] = "a symbolic link"
    return made


def test_special_files_are_refused_without_being_opened(tmp_path):
    for name, what in special_files(tmp_path).items():
        check = (
            outdir.check_folder
            if "." not in name
            else outdir.check_html
            if name.endswith(".html")
            else outdir.check_plot
        )
        with pytest.raises(OutputError, match=f"is {what}"):
            check(tmp_path / name)  # a FIFO opened for reading would hang here


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["axis", "missing.yaml", "--html", "fifo.html"], "is a FIFO, not a regular file"),
        (["axis", "missing.yaml", "--plot", "fifo.png"], "is a FIFO, not a regular file"),
        (["axis", "missing.yaml", "--plot", "sock.png"], "is a socket"),
        (["machine", "missing.yaml", "--out", "fifo"], "is a FIFO, not a folder"),
        (["machine", "missing.yaml", "--out", "/proc/x"], "under /proc, a kernel file system"),
        (["axis", "missing.yaml", "--html", "/proc/x.html"], "under /proc"),
        (["axis", "missing.yaml", "--plot", "/sys/x.png"], "under /sys"),
        (["axis", "missing.yaml", "--plot", "/dev/x.png"], "kernel file system (devtmpfs)"),
        (["machine", "missing.yaml", "--out", "n" * 240], "bytes long; give one of at most"),
        (["catalog", "import-mgdb", str(MGDB), "--out", "/proc/self/x"], "under /proc"),
    ],
    ids=[
        "html_fifo",
        "plot_fifo",
        "plot_socket",
        "out_fifo",
        "out_proc",
        "html_proc",
        "plot_sys",
        "plot_dev",
        "out_too_long",
        "import_proc",
    ],
)
def test_output_targets_are_refused_up_front(tmp_path, argv, message):
    """Exit 8 before any work: the case file does not even exist (that would be exit 4)."""
    special_files(tmp_path)
    if "/dev/x.png" in argv and os.path.realpath("/dev") != "/dev":
        pytest.skip("no /dev here")
    code, out, err = finish(cli(argv, tmp_path), timeout=60)
    assert (code, out) == (8, "") and err.count("\n") == 1, err
    assert err.startswith("mdsel: error: ") and message in err, err
    assert not os.path.exists("/proc/x") and (tmp_path / "fifo.html").exists()


def test_a_read_only_file_system_is_refused(tmp_path, monkeypatch):
    statvfs = os.statvfs

    def read_only(path):
        st = statvfs(path)
        return os.statvfs_result((*st[:8], st.f_flag | os.ST_RDONLY, *st[9:]))

    monkeypatch.setattr(outdir.os, "statvfs", read_only)
    for check, name in [(outdir.check_plot, "m.png"), (outdir.check_folder, "out")]:
        with pytest.raises(OutputError, match="read-only file system"):
            check(tmp_path / name)


@pytest.mark.parametrize(
    ("chart", "message"),
    [("nonsense", "write the pair as MOTOR+REDUCER"), ("NOPE+direct", "no motor named 'NOPE'")],
)
def test_a_bad_chart_is_refused_before_the_png_is_written(tmp_path, chart, message):
    argv = ["axis", str(SMALL), "--axis", "a1", "--plot", "m.png", "--html", "r.html"]
    code, out, err = finish(cli([*argv, "--chart", chart], tmp_path))
    assert (code, out) == (4, "") and err.count("\n") == 1 and message in err, err
    assert list(tmp_path.iterdir()) == []
