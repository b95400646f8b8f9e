"""Output folders and files that never destroy anything (``--out DIR``, ``--plot FILE``,
``--html FILE``): mdsel only ever removes or replaces what it can prove it wrote.

* :func:`check_folder` / :func:`write_folder`: ``--out DIR`` is a folder that does not
  exist yet (its parent must), or one mdsel made before. Such a folder holds
  :data:`MANIFEST`, which lists every file mdsel wrote there with its SHA-256; it is
  mdsel's only if the manifest is well formed (``"files"`` a list of ``{"name",
  "sha256"}``, plain names), every listed file is still there with that hash, and nothing
  else is in the folder. Anything else (a folder of the user's, ``.``, a file, a FIFO, a
  folder where a file was added or edited, a forged or older manifest) is refused with
  an :class:`~mdsel.exceptions.OutputError` (exit 8) before any work is done, and again,
  under a lock, just before the folder is replaced. An older bundle is removed file by
  file, each only if its hash still matches.
* The bundle is built in a hidden sibling ``.DIR.mdsel-XXXXXXXX`` (holding
  :data:`BUILDING`, a marker bound to that folder's inode, and a ``flock`` while its run
  lives), then put in place by an atomic exchange of the two folders (Linux
  ``renameat2(RENAME_EXCHANGE)``): no instant exists where neither the old nor the new
  bundle is at ``DIR``. Where the exchange is not available, the old bundle is moved
  aside to ``.DIR.old-XXXXXXXX/bundle`` and the new one renamed in, with SIGINT and
  SIGTERM deferred (a Python-level handler, so a signal delivered to any thread waits).
  SIGINT and SIGTERM while building delete the hidden folder (SIGTERM is turned into
  :class:`Terminated`). Concurrent runs on one folder take turns on a lock of the parent
  folder (``flock``): each leaves a complete bundle, the last one wins.
* A run killed outright (SIGKILL, power loss) can leave ``.DIR.old-*`` or
  ``.DIR.mdsel-*`` behind; the next run on ``DIR`` recovers them (:func:`recover`),
  saying so on stderr: an old bundle moved aside is put back if ``DIR`` is missing, a
  half-built folder is removed only if it carries its marker, a complete bundle only file
  by file against its manifest; anything it cannot prove is mdsel's is left in place.
* :func:`check_plot` / :func:`write_png` and :func:`check_html` / :func:`write_html`:
  ``--plot FILE`` must end in ``.png``, ``--html FILE`` in ``.html`` (or ``.htm``); the
  file must be new or a regular file (not a folder, FIFO, device, socket or symbolic
  link: checked with ``lstat``, never opened), in an existing writable folder that is not
  a kernel file system (``/proc``, ``/sys``, ``/dev``) nor read-only. An existing file is
  replaced only if mdsel wrote it, proved by an exact, anchored signature: a page's first
  line is :data:`HTML_SIGNATURE` with the SHA-256 of the rest of the page; an image's
  first chunk after IHDR is a ``tEXt`` chunk ``mdsel`` holding the SHA-256 of the image
  without that chunk. An edited file no longer matches and is kept. The write is a
  temporary sibling and a rename, with SIGINT and SIGTERM cleaned up as for folders.
* :func:`file_name`: the name of a file derived from names of the input (axes, motors,
  families): a readable slug plus a short hash, so any text is allowed in a name.

This module is the only writer of mdsel's outputs (``machine --out``, ``axis --plot`` and
``--html``, ``catalog import-mgdb --out``).
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import hashlib
import json
import os
import re
import shutil
import signal
import stat
import struct
import sys
import tempfile
import threading
import unicodedata
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path

from mdsel.exceptions import OutputError

MANIFEST = "mdsel-manifest.json"
"""The file that marks a folder as written by mdsel; it lists the folder's files."""
BUILDING = ".mdsel-building"
"""The marker inside a bundle being built (bound to the folder's device and inode)."""
PNG_KEYWORD = b"mdsel"
"""Keyword of the PNG ``tEXt`` chunk that signs an image written by mdsel."""
HTML_MARK = "<meta name='generator' content='mdsel'>"
"""The tag in the head of every HTML report (informative; the proof is the signature)."""
HTML_SIGNATURE = "<!-- written by mdsel; sha256 of the rest: {} -->\n"
"""The first line of every HTML page mdsel writes (the SHA-256 of what follows it)."""
MAX_MANIFEST_BYTES = 1 << 20
"""A larger manifest is not mdsel's."""
NAME_MAX = 255
"""Bytes in one file name (Linux, macOS, Windows)."""
PSEUDO_FS = frozenset(
    "proc sysfs devtmpfs devpts cgroup cgroup2 debugfs tracefs securityfs configfs pstore "
    "bpf efivarfs fusectl mqueue binfmt_misc selinuxfs autofs".split()
)
"""Kernel file systems: nothing is written there."""

_SIGNALS = (signal.SIGINT, signal.SIGTERM)
_HEX64 = re.compile(r"[0-9a-f]{64}")
_TEMP_TAG = r"[a-z0-9_]{8}"  # the random part of a tempfile name
_PNG_HEAD = b"\x89PNG\r\n\x1a\n"
_USE_EXCHANGE = True  # the tests turn it off to run the two-rename fallback


class Terminated(BaseException):
    """SIGTERM arrived while an output was being written (the CLI exits 143)."""


def _mid_swap(stage: str) -> None:
    """Called between the steps of a swap (``exchanged``, ``moved-aside``); a hook for the
    tests, which widen the window with a pause."""


def _note(text: str) -> None:
    sys.stderr.write(f"mdsel: note: {' '.join(text.split())}\n")
    sys.stderr.flush()


# -- targets: where mdsel may write ------------------------------------------------------


def _mount_type(real: str) -> str | None:
    """The file-system type of the mount holding the resolved path ``real`` (Linux)."""
    try:
        lines = Path("/proc/self/mountinfo").read_text().splitlines()
    except OSError:
        return None
    best, kind = "", None
    for line in lines:
        left, _, right = line.partition(" - ")
        fields = left.split()
        if len(fields) < 5 or not right:
            continue
        point = re.sub(r"\\([0-7]{3})", lambda m: chr(int(m[1], 8)), fields[4])
        inside = real == point or real.startswith(point.rstrip("/") + "/")
        if inside and len(point) >= len(best):
            best, kind = point, right.split()[0]
    return kind


def _pseudo(folder: Path) -> str | None:
    """Why nothing may be written in ``folder`` (a kernel file system), or None."""
    real = os.path.realpath(folder)
    for top in ("/proc", "/sys"):
        if real == top or real.startswith(top + "/"):
            return f"is under {top}, a kernel file system"
    kind = _mount_type(real)
    if kind in PSEUDO_FS:
        return f"is on a kernel file system ({kind})"
    return None


def _usable_parent(path: Path) -> Path:
    """The folder of ``path``, refused unless it is an existing, writable folder on a
    writable, ordinary file system; ``path``'s name must also fit a file system."""
    parent = path.absolute().parent
    try:
        ok_dir = parent.is_dir()
        exists = parent.exists()
        size = len(os.fsencode(path.name))
    except (OSError, ValueError) as exc:
        why = getattr(exc, "strerror", None) or str(exc)
        raise OutputError(f"cannot be used ({why})", str(path)) from None
    if not ok_dir:
        what = "is a file, not a folder" if exists else "does not exist; create it first"
        raise OutputError(f"its folder {str(parent)!r} {what}", str(path))
    if size + 24 > NAME_MAX:  # room for the temporary sibling's prefix and suffix
        raise OutputError(
            f"its name is {size} bytes long; give one of at most {NAME_MAX - 24}", str(path)
        )
    why = _pseudo(parent)
    if why:
        raise OutputError(f"its folder {str(parent)!r} {why}; write elsewhere", str(path))
    statvfs = getattr(os, "statvfs", None)  # not on Windows
    read_only = statvfs is not None and bool(statvfs(parent).f_flag & os.ST_RDONLY)
    if read_only or not os.access(parent, os.W_OK | os.X_OK):
        where = "is on a read-only file system" if read_only else "is not writable"
        raise OutputError(f"its folder {str(parent)!r} {where}", str(path))
    return parent


_KINDS = (
    (stat.S_ISREG, "a file"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISSOCK, "a socket"),
    (stat.S_ISCHR, "a device"),
    (stat.S_ISBLK, "a device"),
    (stat.S_ISLNK, "a symbolic link"),
    (stat.S_ISDIR, "a folder"),
)


def _kind(mode: int) -> str:
    for test, word in _KINDS:
        if test(mode):
            return word
    return "not a regular file"


def _open_regular(path: Path) -> int | None:
    """A read descriptor of ``path`` if it is a regular file (never a FIFO: opened
    non-blocking, without following a link, then checked), else None."""
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        fd = os.open(path, flags)
    except OSError:
        return None
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        return None
    return fd


def _sha256(path: Path, skip: tuple[int, int] | None = None) -> str | None:
    """SHA-256 of the regular file ``path`` (without the bytes ``skip`` = (start, stop)),
    or None if it is not a regular file."""
    fd = _open_regular(path)
    if fd is None:
        return None
    h = hashlib.sha256()
    pos = 0
    with os.fdopen(fd, "rb") as f:
        while block := f.read(1 << 20):
            start, pos = pos, pos + len(block)
            if skip is not None:
                lo, hi = skip[0] - start, skip[1] - start
                block = block[: max(lo, 0)] + block[max(hi, 0) :]
            h.update(block)
    return h.hexdigest()


# -- manifests: which files of a folder mdsel wrote --------------------------------------


def plain_name(name) -> bool:
    """Whether ``name`` is one file name of a folder (no separator, NUL, ``.``, ``..``)."""
    return (
        isinstance(name, str)
        and name not in ("", ".", "..", MANIFEST, BUILDING)
        and not set(name) & {"/", "\\", "\0"}
        and len(name.encode("utf-8", "surrogateescape")) <= NAME_MAX
    )


def _listing(data: object) -> dict[str, str] | str:
    """{name: sha256} of a parsed manifest, or why it is not a valid one."""
    if not isinstance(data, dict) or data.get("written_by") != "mdsel":
        return "its manifest is not mdsel's"
    files = data.get("files")
    if not isinstance(files, list):
        return 'its manifest\'s "files" is not a list of {name, sha256} entries'
    if files and all(isinstance(f, str) for f in files):
        return (
            "its manifest lists names without content hashes (sha256): written by hand or by "
            "an mdsel older than issue 23; if nothing in it is yours, delete it yourself"
        )
    listed: dict[str, str] = {}
    for f in files:
        ok = isinstance(f, dict) and set(f) == {"name", "sha256"}
        if not ok or not isinstance(f["sha256"], str) or not _HEX64.fullmatch(f["sha256"]):
            return "its manifest lists a file without its content hash (sha256)"
        if not plain_name(f["name"]) or f["name"] in listed:
            return f"its manifest lists {str(f['name'])[:80]!r}, which is not a plain file name"
        listed[f["name"]] = f["sha256"]
    return listed


def _read_listing(folder: Path) -> dict[str, str] | str:
    fd = _open_regular(folder / MANIFEST)
    if fd is None:
        return f"no {MANIFEST}"
    with os.fdopen(fd, "rb") as f:
        raw = f.read(MAX_MANIFEST_BYTES + 1)
    if len(raw) > MAX_MANIFEST_BYTES:
        return f"{MANIFEST} is larger than {MAX_MANIFEST_BYTES} bytes"
    try:
        data = json.loads(raw.decode("utf-8"))
    except ValueError:
        return f"{MANIFEST} is not valid JSON"
    return _listing(data)


def verify(folder) -> tuple[dict[str, str] | None, str | None]:
    """(the manifest's {name: sha256}, None) if mdsel can prove it wrote everything in
    ``folder``, else (None, why not)."""
    folder = Path(folder)
    listed = _read_listing(folder)
    if isinstance(listed, str):
        return None, f"was not made by mdsel ({listed})"
    try:
        present = sorted(os.listdir(folder))
    except OSError as exc:
        return None, f"cannot be read ({exc.strerror})"
    for name in present:
        if name != MANIFEST and name not in listed:
            return None, f"holds {name!r}, which mdsel did not write there"
    for name, digest in listed.items():
        if name not in present:
            return None, f"lacks {name!r}, which its manifest lists"
        if _sha256(folder / name) != digest:
            return None, f"holds {name!r}, which changed since mdsel wrote it"
    return listed, None


def _write_manifest(folder: Path, command: str) -> None:
    files = []
    for name in sorted(os.listdir(folder)):
        if name == BUILDING:
            continue
        digest = _sha256(folder / name)
        if digest is None or not plain_name(name):
            raise RuntimeError(f"a bundle holds only plain files, not {name!r}")
        files.append({"name": name, "sha256": digest})
    manifest = {"written_by": "mdsel", "format": 2, "command": command, "files": files}
    (folder / MANIFEST).write_text(json.dumps(manifest, indent=1), encoding="utf-8")


def _remove_bundle(folder: Path, listed: dict[str, str]) -> list[str]:
    """Remove the files of ``listed`` whose hash still matches, the manifest and the
    folder; returns what is left (never removed: mdsel cannot prove it wrote it)."""
    for name, digest in listed.items():
        if _sha256(folder / name) == digest:
            (folder / name).unlink()
    with contextlib.suppress(OSError):
        (folder / MANIFEST).unlink()
    try:
        left = sorted(os.listdir(folder))
        if not left:
            folder.rmdir()
    except OSError:
        return ["?"]
    return left


# -- building folders: the marker and the run's lock -------------------------------------


def _marker_text(st: os.stat_result) -> str:
    return f"mdsel is building this folder (device {st.st_dev}, inode {st.st_ino})\n"


def _claim(folder: Path) -> int:
    """Mark ``folder`` (just made by this run) as mdsel's and lock it while the run lives;
    returns the lock's descriptor."""
    fd = os.open(folder, os.O_RDONLY)
    _flock(fd, blocking=True)
    (folder / BUILDING).write_text(_marker_text(os.fstat(fd)), encoding="utf-8")
    return fd


def _flock(fd: int, blocking: bool) -> bool:
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock
        return True
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | (0 if blocking else fcntl.LOCK_NB))
    except BlockingIOError:
        return False
    return True


def _marked(folder: Path) -> bool:
    """Whether ``folder`` carries this folder's own marker (a copy elsewhere does not)."""
    fd = _open_regular(folder / BUILDING)
    if fd is None:
        return False
    with os.fdopen(fd, "rb") as f:
        text = f.read(512)
    return text == _marker_text(os.lstat(folder)).encode()


@contextlib.contextmanager
def _locked(folder: Path) -> Iterator[None]:
    """An exclusive ``flock`` on ``folder`` (no lock file is left behind)."""
    fd = os.open(folder, os.O_RDONLY)
    try:
        _flock(fd, blocking=True)
        yield
    finally:
        os.close(fd)  # releases the lock


# -- recovery of what a killed run left --------------------------------------------------


def _leftovers(out: Path) -> list[Path]:
    pattern = re.compile(rf"\.{re.escape(out.name)}\.(old|mdsel)-{_TEMP_TAG}")
    parent = out.absolute().parent
    found = [parent / n for n in sorted(os.listdir(parent)) if pattern.fullmatch(n)]
    return [p for p in found if not p.is_symlink() and p.is_dir()]


def _recover_old(old: Path, out: Path) -> None:
    """``.DIR.old-*``: an old bundle a run moved aside (``bundle`` inside) and was killed."""
    inside = sorted(os.listdir(old))
    if not inside:
        old.rmdir()
        return
    bundle = old / "bundle"
    if inside != ["bundle"] or bundle.is_symlink() or not bundle.is_dir():
        _note(f"left {old} in place: it is not a bundle mdsel moved aside")
        return
    if not os.path.lexists(out):
        os.rename(bundle, out)
        old.rmdir()
        _note(f"restored {out} from {old.name}, where a stopped run had moved it aside")
        return
    listed, why = verify(bundle)
    if listed is not None and not _remove_bundle(bundle, listed):
        old.rmdir()
        _note(f"removed {old.name}: the older bundle a stopped run had replaced")
    else:
        _note(f"left {old} in place: {out.name}'s older bundle, which {why or 'changed'}")


def _recover_temp(tmp: Path) -> None:
    """``.DIR.mdsel-*``: a bundle a killed run was building, or an old one it had swapped
    out (complete, with its manifest)."""
    if _marked(tmp):
        shutil.rmtree(tmp)
        _note(f"removed {tmp.name}: a half-written bundle left by a stopped run")
        return
    listed, why = verify(tmp)
    if listed is not None and not _remove_bundle(tmp, listed):
        _note(f"removed {tmp.name}: a complete bundle left by a stopped run")
    else:
        _note(f"left {tmp} in place: mdsel cannot prove it wrote it ({why or 'it changed'})")


def recover(out) -> None:
    """Recover the ``.DIR.old-*`` and ``.DIR.mdsel-*`` folders a killed run left beside
    ``out`` (module docstring), each said on stderr. Folders a live run holds are left."""
    out = Path(out)
    with _locked(out.absolute().parent):
        _recover_unlocked(out)


def _recover_unlocked(out: Path) -> None:
    for left in _leftovers(out):
        fd = os.open(left, os.O_RDONLY)
        try:
            if not _flock(fd, blocking=False):
                continue  # a live run is building it
            if ".old-" in left.name[len(out.name) + 1 :]:
                _recover_old(left, out)
            else:
                _recover_temp(left)
        finally:
            os.close(fd)


# -- folders -----------------------------------------------------------------------------


def check_folder(out) -> Path:
    """Refuse ``out`` unless mdsel may write a bundle there (see the module docstring);
    what a killed run left beside it is recovered first."""
    out = Path(out)
    _usable_parent(out)
    try:
        # under the parent's lock: another run's swap is never seen half done
        with _locked(out.absolute().parent):
            _recover_unlocked(out)
            why = _refusal(out)
    except OSError as exc:
        raise OutputError(f"cannot be used ({exc.strerror})", str(out)) from None
    if why:
        raise OutputError(f"{why}; give a new folder (mdsel never deletes your files)", str(out))
    return out


def _refusal(out: Path) -> str | None:
    """Why the bundle at ``out`` may not be replaced (None: it is new or mdsel's)."""
    try:
        mode = os.lstat(out).st_mode
    except FileNotFoundError:
        return None
    if not stat.S_ISDIR(mode):
        return f"exists and is {_kind(mode)}, not a folder"
    return verify(out)[1]


@contextlib.contextmanager
def terminate_raises() -> Iterator[None]:
    """SIGTERM raises :class:`Terminated` (main thread only), so cleanup code runs: around
    the writing of an output here, and around a whole command in :mod:`mdsel.cli`."""

    def handler(signum, frame):
        raise Terminated

    try:
        old = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT/SIGTERM wait until the block is done, then are delivered to the handlers
    they had. In the main thread the handlers are replaced by one that records the
    signal: Python runs signal handlers in the main thread whichever thread the kernel
    delivered the signal to, so a signal waits in every thread. Elsewhere, this
    thread's signal mask blocks them."""
    if threading.current_thread() is not threading.main_thread():
        try:
            mask = signal.pthread_sigmask(signal.SIG_BLOCK, _SIGNALS)
        except (AttributeError, OSError):
            mask = None
        try:
            yield
        finally:
            if mask is not None:
                signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        return
    got: list[int] = []
    old = {s: signal.signal(s, lambda signum, frame: got.append(signum)) for s in _SIGNALS}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        for signum in dict.fromkeys(got):
            signal.raise_signal(signum)


def _renameat2():
    if not _USE_EXCHANGE or not sys.platform.startswith("linux"):
        return None
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):  # glibc < 2.28, musl
        return None
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    return fn


def _exchange(a: Path, b: Path) -> bool:
    """Swap the folders ``a`` and ``b`` atomically (``renameat2(RENAME_EXCHANGE)``);
    False when the system or the file system cannot."""
    fn = _renameat2()
    if fn is None:
        return False
    at_fdcwd, rename_exchange = -100, 2
    if fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _swap(tmp: Path, out: Path) -> None:
    """Put the bundle ``tmp`` at ``out``; an older mdsel bundle there is removed file by
    file (module docstring). Runs with signals held, under the parent's lock."""
    if not os.path.lexists(out):
        os.rename(tmp, out)
        return
    listed, why = verify(out) if os.path.isdir(out) else (None, "is not a folder")
    if listed is None:
        raise OutputError(f"{why}; give a new folder (mdsel never deletes your files)", str(out))
    if _exchange(tmp, out):  # tmp now holds the old bundle
        _mid_swap("exchanged")
        old = tmp
    else:
        aside = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
        old = aside / "bundle"
        os.rename(out, old)
        _mid_swap("moved-aside")
        try:
            os.rename(tmp, out)
        except OSError as exc:
            os.rename(old, out)
            aside.rmdir()
            raise OutputError(f"cannot be written ({exc.strerror})", str(out)) from None
    left = _remove_bundle(old, listed)
    if old.name == "bundle" and not left:
        old.parent.rmdir()
    if left:
        _note(f"left {old} in place: it changed while it was replaced ({', '.join(left)})")


class Bundle:
    """The files of one bundle being built: the only way to put a file in it. Each file is
    written here, by name (a plain name: no folder, no ``..``, no NUL, not hidden, once),
    so the manifest's hashes cover exactly what the command wrote."""

    def __init__(self, folder: Path) -> None:
        self._folder = folder
        self.names: list[str] = []

    def write(self, name: str, data: bytes | str) -> None:
        """Write ``data`` (text is written as UTF-8) as the bundle file ``name``."""
        if not plain_name(name) or name.startswith(".") or name in (MANIFEST, BUILDING):
            raise ValueError(f"{name!r} is not a plain file name for a bundle")
        if name in self.names:
            raise ValueError(f"{name!r} is written twice into one bundle")
        raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
        (self._folder / name).write_bytes(raw)
        self.names.append(name)


def write_folder(out, fill: Callable[[Bundle], None], command: str = "") -> Path:
    """Build a bundle with ``fill(bundle)`` (:class:`Bundle`: every file through it) and put
    it at ``out`` safely (module docstring)."""
    out = check_folder(out)
    parent = out.absolute().parent
    with terminate_raises():
        tmp: Path | None = None
        fd = None
        placed = False
        try:
            # a signal between mkdtemp and the name being kept would leave the folder
            # behind: it waits until tmp is set, then raises inside this try
            with _signals_held():
                tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.mdsel-", dir=parent))
            fd = _claim(tmp)
            fill(Bundle(tmp))
            _write_manifest(tmp, command)
            (tmp / BUILDING).unlink()
            os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes it private
            with _signals_held(), _locked(parent):
                _swap(tmp, out)
                placed = True
        except BaseException:
            if tmp is not None and not placed:
                shutil.rmtree(tmp, ignore_errors=True)  # made by this run, this second
            raise
        finally:
            if fd is not None:
                os.close(fd)
    return out


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# -- files: --plot and --html ------------------------------------------------------------


def _check_file(path, suffixes: tuple[str, ...], what: str, example: str, ours) -> Path:
    """Refuse an output file mdsel cannot or may not write: the wrong extension, not a
    regular file, a missing, read-only or kernel folder, or an existing file ``ours(path)``
    does not prove is mdsel's."""
    path = Path(path)
    if path.suffix.lower() not in suffixes:
        raise OutputError(
            f"{what}; give a name ending in {suffixes[0]}, not {path.suffix or 'none'!r}",
            str(path),
        )
    _usable_parent(path)
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return path
    except OSError as exc:
        raise OutputError(f"cannot be used ({exc.strerror})", str(path)) from None
    if stat.S_ISDIR(mode):
        raise OutputError(f"is a folder; give a file name such as {example}", str(path))
    if not stat.S_ISREG(mode):
        raise OutputError(f"is {_kind(mode)}, not a regular file; give a new name", str(path))
    if not ours(path):
        raise OutputError(
            "exists and was not written by mdsel (no intact mdsel signature); choose another name",
            str(path),
        )
    return path


def _write_file(path: Path, data: bytes) -> Path:
    """``data`` to ``path`` through a temporary sibling and a rename: an error or a signal
    (SIGINT, SIGTERM) leaves the old file as it was and no temporary file behind."""
    with terminate_raises():
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            os.chmod(tmp, 0o666 & ~_umask())  # as a plain open() would create it
            with _signals_held():
                os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    return path


def sign_html(text: str) -> bytes:
    """The page ``text`` as mdsel writes it: :data:`HTML_SIGNATURE` first, then ``text``."""
    body = text.encode("utf-8")
    return HTML_SIGNATURE.format(hashlib.sha256(body).hexdigest()).encode("ascii") + body


def html_is_ours(path) -> bool:
    """Whether the file ``path`` is a page mdsel wrote, unchanged: its first line is
    exactly the signature, whose hash is that of the rest of the file."""
    fd = _open_regular(Path(path))
    if fd is None:
        return False
    size = len(HTML_SIGNATURE.format("0" * 64))
    with os.fdopen(fd, "rb") as f:
        head = f.read(size).decode("ascii", "replace")
    prefix, suffix = HTML_SIGNATURE.split("{}")
    digest = head[len(prefix) : len(prefix) + 64]
    if len(head) != size or head != prefix + digest + suffix or not _HEX64.fullmatch(digest):
        return False
    return _sha256(Path(path), skip=(0, size)) == digest


def mark_png(data: bytes) -> bytes:
    """``data`` (a PNG) with a ``tEXt`` chunk ``mdsel`` right after IHDR holding
    ``sha256=<hex>``, the SHA-256 of ``data``."""
    if data[:8] != _PNG_HEAD or data[12:16] != b"IHDR":
        raise ValueError("not a PNG")
    body = b"tEXt" + PNG_KEYWORD + b"\x00sha256=" + hashlib.sha256(data).hexdigest().encode()
    chunk = struct.pack(">I", len(body) - 4) + body + struct.pack(">I", zlib.crc32(body))
    end_ihdr = 8 + 4 + 4 + struct.unpack(">I", data[8:12])[0] + 4
    return data[:end_ihdr] + chunk + data[end_ihdr:]


def png_is_ours(path) -> bool:
    """Whether the file ``path`` is an image mdsel wrote, unchanged: its chunk right after
    IHDR is exactly mdsel's ``tEXt`` chunk (valid CRC), whose hash is that of the file
    without the chunk."""
    fd = _open_regular(Path(path))
    if fd is None:
        return False
    n = len(PNG_KEYWORD) + 8 + 64  # keyword, NUL, "sha256=", hex
    with os.fdopen(fd, "rb") as f:
        head = f.read(33 + 12 + n)
    body = head[37:41 + n]  # fmt: skip
    ok = (
        len(head) == 33 + 12 + n
        and head[:8] == _PNG_HEAD
        and head[8:16] == b"\x00\x00\x00\x0dIHDR"
        and head[33:37] == struct.pack(">I", n)
        and body[:4 + len(PNG_KEYWORD) + 8] == b"tEXt" + PNG_KEYWORD + b"\x00sha256="
        and head[41 + n :] == struct.pack(">I", zlib.crc32(body))
    )  # fmt: skip
    digest = body[-64:].decode("ascii", "replace")
    if not ok or not _HEX64.fullmatch(digest):
        return False
    return _sha256(Path(path), skip=(33, 33 + 12 + n)) == digest


def check_plot(path) -> Path:
    """Refuse a ``--plot`` path mdsel cannot or may not write (module docstring)."""
    return _check_file(path, (".png",), "the map is a PNG image", "map.png", png_is_ours)


def check_html(path) -> Path:
    """Refuse an ``--html`` path mdsel cannot or may not write (module docstring)."""
    return _check_file(
        path, (".html", ".htm"), "the report is an HTML page", "report.html", html_is_ours
    )


def write_html(path, text: str) -> Path:
    """Write the HTML page ``text``, signed (:func:`sign_html`), to ``path`` (checked by
    :func:`check_html`) atomically."""
    return _write_file(check_html(path), sign_html(text))


def write_png(path, data: bytes) -> Path:
    """Write PNG ``data`` to ``path`` (checked by :func:`check_plot`) atomically, signed."""
    return _write_file(check_plot(path), mark_png(data))


# -- names that become file names --------------------------------------------------------


def _slug(name: str, width: int) -> str:
    ascii_ = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode()
    text = re.sub(r"[^A-Za-z0-9.+-]+", "_", ascii_)
    return text.strip("._-+")[:width].rstrip("._-+")


def file_name(prefix: str, *names: str, suffix: str = "") -> str:
    """``prefix`` + a readable slug of ``names`` + ``-`` + a short hash of them + ``suffix``:
    any text may be a name (``/``, NUL, 300 characters, ``$...$``); distinct names give
    distinct file names (the hash) within the file system's limits.

    >>> file_name("pairs_", "a1/x", suffix=".csv")
    'pairs_a1_x-54118c86be.csv'
    """
    key = json.dumps([str(n) for n in names]).encode()
    digest = hashlib.sha256(key).hexdigest()[:10]
    slug = "_".join(s for s in (_slug(str(n), 40) for n in names) if s) or "x"
    return f"{prefix}{slug}-{digest}{suffix}"


__all__ = [
    "BUILDING",
    "HTML_MARK",
    "HTML_SIGNATURE",
    "MANIFEST",
    "PNG_KEYWORD",
    "Bundle",
    "Terminated",
    "check_folder",
    "check_html",
    "check_plot",
    "file_name",
    "html_is_ours",
    "mark_png",
    "plain_name",
    "png_is_ours",
    "recover",
    "sign_html",
    "terminate_raises",
    "verify",
    "write_folder",
    "write_html",
    "write_png",
]
