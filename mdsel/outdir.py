"""Output folders and files that never destroy anything (``--out DIR``, ``--plot FILE``).

* :func:`check_folder` / :func:`write_folder`: ``--out DIR`` is a folder that does not
  exist yet (its parent must), or one mdsel made before: it holds :data:`MANIFEST`, which
  lists every file mdsel wrote there, and nothing else. Anything else (a folder of the
  user's, ``.``, a file, a folder holding a file mdsel did not write) is refused with an
  :class:`~mdsel.exceptions.OutputError` before any work is done, and again, under a lock,
  just before the folder is replaced.
* The bundle is built in a temporary sibling folder and moved into place by ``rename``;
  an older bundle is moved aside first and deleted only once the new one is in place.
  SIGINT and SIGTERM while building delete the temporary folder (SIGTERM is turned into
  :class:`Terminated`); both are held back during the two renames, so a signal never
  leaves the folder missing. Concurrent runs on the same folder take turns on a lock of
  the parent folder (``flock``): each leaves a complete bundle, the last one wins.
* :func:`check_plot` / :func:`write_png` and :func:`check_html` / :func:`write_html`:
  ``--plot FILE`` must end in ``.png``, ``--html FILE`` in ``.html`` (or ``.htm``); the
  file must sit in an existing writable folder and not be a folder; an existing file is
  replaced only if mdsel wrote it (its PNG carries :data:`PNG_MARK`, its page
  :data:`HTML_MARK`); the write is a temporary sibling and a rename, with SIGINT and
  SIGTERM cleaned up as for folders.

This module is the only writer of mdsel's outputs (``machine --out``, ``axis --plot`` and
``--html``, ``catalog import-mgdb --out``).
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import struct
import tempfile
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path

from mdsel.exceptions import OutputError

MANIFEST = "mdsel-manifest.json"
"""The file that marks a folder as written by mdsel; it lists the folder's files."""
PNG_MARK = b"written by mdsel"
"""Text of the PNG ``tEXt`` chunk that marks an image as written by mdsel."""
HTML_MARK = "<meta name='generator' content='mdsel'>"
"""The tag in the head of every HTML report that marks it as written by mdsel."""

_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Terminated(BaseException):
    """SIGTERM arrived while an output was being written (the CLI exits 143)."""


def _where(path: Path) -> str:
    return str(path)


def _usable_parent(path: Path) -> Path:
    parent = path.absolute().parent
    try:
        ok_dir = parent.is_dir()
        exists = parent.exists()
    except OSError as exc:
        raise OutputError(f"its folder cannot be used ({exc.strerror})", _where(path)) from None
    if not ok_dir:
        what = "is a file, not a folder" if exists else "does not exist; create it first"
        raise OutputError(f"its folder {str(parent)!r} {what}", str(path))
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"its folder {str(parent)!r} is not writable", str(path))
    return parent


def _foreign(folder: Path) -> str | None:
    """Why mdsel may not replace ``folder`` (an existing folder), or None if it may."""
    try:
        listed = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))["files"]
        present = sorted(p.name for p in folder.iterdir())
    except (OSError, ValueError, KeyError, TypeError):
        return f"exists and was not made by mdsel (no readable {MANIFEST})"
    extra = [n for n in present if n != MANIFEST and n not in listed]
    if extra:
        return f"holds {extra[0]!r}, which mdsel did not write there"
    return None


def check_folder(out) -> Path:
    """Refuse ``out`` unless mdsel may write a bundle there (see the module docstring)."""
    out = Path(out)
    _usable_parent(out)
    try:
        # under the parent's lock: another run's swap (moving its old bundle aside, then
        # renaming its new one in) is never seen half done
        with _locked(out.absolute().parent):
            if out.is_symlink() or (out.exists() and not out.is_dir()):
                raise OutputError("exists and is not a folder; give a new folder name", str(out))
            why = _foreign(out) if out.exists() else None
    except OSError as exc:
        raise OutputError(f"cannot be used ({exc.strerror})", str(out)) from None
    if why:
        raise OutputError(f"{why}; give a new folder (mdsel never deletes your files)", str(out))
    return out


@contextlib.contextmanager
def _terminate_raises() -> Iterator[None]:
    """SIGTERM raises :class:`Terminated` (main thread only), so cleanup code runs."""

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
    """SIGINT/SIGTERM wait until the block is done (then they are delivered)."""
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, _SIGNALS)
    except (AttributeError, ValueError, OSError):
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def _locked(folder: Path) -> Iterator[None]:
    """An exclusive ``flock`` on ``folder`` (no lock file is left behind)."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock
        yield
        return
    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _swap(tmp: Path, out: Path) -> None:
    """Move ``tmp`` to ``out`` (an older mdsel bundle there is moved aside, then deleted)."""
    old = None
    if out.exists():
        why = _foreign(out)
        if why:
            raise OutputError(
                f"{why}; give a new folder (mdsel never deletes your files)", str(out)
            )
        old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
        os.rename(out, old / "bundle")
    try:
        os.rename(tmp, out)
    except OSError as exc:
        if old is not None:
            os.rename(old / "bundle", out)
            old.rmdir()
        raise OutputError(f"cannot be written ({exc.strerror})", str(out)) from None
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def write_folder(out, fill: Callable[[Path], None], command: str = "") -> Path:
    """Build a bundle with ``fill(folder)`` and put it at ``out`` safely (module docstring)."""
    out = check_folder(out)
    parent = out.absolute().parent
    with _terminate_raises():
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.mdsel-", dir=parent))
        try:
            fill(tmp)
            files = sorted(p.name for p in tmp.iterdir())
            manifest = {"written_by": "mdsel", "command": command, "files": files}
            (tmp / MANIFEST).write_text(json.dumps(manifest, indent=1), encoding="utf-8")
            os.chmod(tmp, 0o777 & ~_umask())  # mkdtemp makes it private
            with _signals_held(), _locked(parent):
                _swap(tmp, out)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
    return out


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _check_file(path, suffixes: tuple[str, ...], what: str, example: str, ours) -> Path:
    """Refuse an output file mdsel cannot or may not write: the wrong extension, a folder,
    a missing or read-only folder, or an existing file ``ours(head)`` does not recognise
    as mdsel's (``head``: its first 4 kB)."""
    path = Path(path)
    if path.suffix.lower() not in suffixes:
        raise OutputError(
            f"{what}; give a name ending in {suffixes[0]}, not {path.suffix or 'none'!r}",
            str(path),
        )
    _usable_parent(path)
    try:
        if path.is_dir():
            raise OutputError(f"is a folder; give a file name such as {example}", str(path))
        if path.exists():
            with open(path, "rb") as f:
                head = f.read(4096)
            if not ours(head):
                raise OutputError(
                    "exists and was not written by mdsel; choose another name", str(path)
                )
    except OSError as exc:
        raise OutputError(f"cannot be used ({exc.strerror})", str(path)) from None
    return path


def _write_file(path: Path, data: bytes) -> Path:
    """``data`` to ``path`` through a temporary sibling and a rename: an error or a signal
    (SIGINT, SIGTERM) leaves the old file as it was and no temporary file behind."""
    with _terminate_raises():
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


def check_plot(path) -> Path:
    """Refuse a ``--plot`` path mdsel cannot or may not write (module docstring)."""
    return _check_file(
        path, (".png",), "the map is a PNG image", "map.png", lambda head: PNG_MARK in head
    )


def check_html(path) -> Path:
    """Refuse an ``--html`` path mdsel cannot or may not write (module docstring)."""
    return _check_file(
        path, (".html", ".htm"), "the report is an HTML page", "report.html",
        lambda head: HTML_MARK.encode() in head,
    )  # fmt: skip


def write_html(path, text: str) -> Path:
    """Write the HTML page ``text`` (it carries :data:`HTML_MARK`) to ``path`` (checked by
    :func:`check_html`) atomically."""
    if HTML_MARK not in text[:4096]:
        raise ValueError("an HTML report carries HTML_MARK in its head")
    return _write_file(check_html(path), text.encode("utf-8"))


def mark_png(data: bytes) -> bytes:
    """``data`` (a PNG) with a ``tEXt`` chunk ``Comment: written by mdsel`` after IHDR."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    body = b"tEXt" + b"Comment\x00" + PNG_MARK
    chunk = struct.pack(">I", len(body) - 4) + body + struct.pack(">I", zlib.crc32(body))
    end_ihdr = 8 + 4 + 4 + struct.unpack(">I", data[8:12])[0] + 4
    return data[:end_ihdr] + chunk + data[end_ihdr:]


def write_png(path, data: bytes) -> Path:
    """Write PNG ``data`` to ``path`` (checked by :func:`check_plot`) atomically, marked."""
    return _write_file(check_plot(path), mark_png(data))


__all__ = [
    "HTML_MARK",
    "MANIFEST",
    "PNG_MARK",
    "Terminated",
    "check_folder",
    "check_html",
    "check_plot",
    "mark_png",
    "write_folder",
    "write_html",
    "write_png",
]
