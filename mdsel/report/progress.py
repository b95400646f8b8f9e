"""A tiny progress bar on stderr for long work (no dependency).

:class:`Progress` follows a whole command: its phases (reading the catalogs, the
theoretical optimum, …) show their name and the seconds spent from the first second, and
once the work reports counts (``bar(done, total)``) the bar fills. A thread redraws it, so a
phase that reports nothing (loading MGDB, the optimiser) is not silent.

``make_progress(enabled)`` returns a callable ``progress(done, total)``. It draws only when
``enabled`` (the CLI passes ``not args.json``) and the stream is an interactive terminal,
waits ``delay`` seconds before drawing anything (short work shows no bar), redraws at most
every ``interval`` seconds and erases its line when ``done >= total``, so that what is
printed next starts on a clean line. Otherwise it is a no-op.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable


def _noop(done: int, total: int) -> None:
    return None


def make_progress(
    enabled: bool,
    label: str = "stage 2",
    stream=None,
    delay: float = 0.5,
    interval: float = 0.1,
    width: int = 30,
) -> Callable[[int, int], None]:
    """``progress(done, total)`` drawing ``label [#####.....]  45 %  38,000/84,390  3 s left``."""
    stream = sys.stderr if stream is None else stream
    try:
        tty = bool(stream.isatty())
    except (AttributeError, ValueError):  # closed or not a file
        tty = False
    if not (enabled and tty):
        return _noop
    start = time.monotonic()
    last_s = -1.0  # when the bar was last drawn [s, monotonic clock]
    drawn = 0  # characters of the bar on the terminal now

    def progress(done: int, total: int) -> None:
        nonlocal last_s, drawn
        now = time.monotonic()
        if done >= total:
            if drawn:
                stream.write("\r" + " " * drawn + "\r")
                stream.flush()
                drawn = 0
            return
        if now - start < delay or now - last_s < interval:
            return
        last_s = now
        frac = min(max(done / total, 0.0), 1.0) if total > 0 else 0.0
        fill = round(frac * width)
        left = ""
        if frac > 0:
            eta = (now - start) * (1 - frac) / frac
            left = f"  {eta:.0f} s left"
        line = (
            f"{label} [{'#' * fill}{'.' * (width - fill)}] {frac * 100:3.0f} %  "
            f"{done:,}/{total:,}{left}"
        )
        pad = max(0, drawn - len(line))
        stream.write("\r" + line + " " * pad)
        stream.flush()
        drawn = len(line)

    return progress


def _is_tty(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # closed or not a file
        return False


class Progress:
    """A phase line and bar on stderr for a whole command, redrawn by a thread.

    ``with Progress(enabled) as bar:`` then ``bar.phase("reading the catalogs")`` before
    each step and ``bar`` itself as the ``progress(done, total)`` callback of the steps
    that count their work (``count_label`` names those counts). Draws only when
    ``enabled`` and ``stream`` is a terminal, from ``delay`` seconds after the command
    starts; the line is erased when the block ends, before the report is printed.
    """

    def __init__(
        self, enabled: bool, count_label: str = "scoring pairs", stream=None,
        delay: float = 0.25, interval: float = 0.2, width: int = 30,
    ) -> None:  # fmt: skip
        self.stream = sys.stderr if stream is None else stream
        self.on = bool(enabled) and _is_tty(self.stream)
        self.count_label, self.delay = count_label, delay
        self.interval, self.width = interval, width
        self.label = "working"
        self.counts: tuple[int, int] | None = None
        self.start = self.phase_start = time.monotonic()
        self.count_start = self.start
        self.drawn = 0  # characters of the line on the terminal now
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def phase(self, label: str) -> None:
        """A new step without counts: its name and its seconds are shown."""
        with self._lock:
            self.label, self.counts, self.phase_start = label, None, time.monotonic()

    def __call__(self, done: int, total: int) -> None:
        with self._lock:
            if self.counts is None:
                self.count_start = time.monotonic()
            self.label, self.counts = self.count_label, (int(done), int(total))

    def line(self, now: float) -> str:
        """The line drawn at ``now`` (monotonic clock)."""
        if self.counts is None:
            return f"{self.label} …  {now - self.phase_start:.0f} s"
        done, total = self.counts
        frac = min(max(done / total, 0.0), 1.0) if total > 0 else 0.0
        fill = round(frac * self.width)
        bar = f"{self.label} [{'#' * fill}{'.' * (self.width - fill)}] {frac * 100:3.0f} %"
        return f"{bar}  {done:,}/{total:,}"

    def _draw(self) -> None:
        now = time.monotonic()
        with self._lock:
            if now - self.start < self.delay:
                return
            text = self.line(now)
            pad = max(0, self.drawn - len(text))
            self.stream.write("\r" + text + " " * pad)
            self.stream.flush()
            self.drawn = len(text)

    def _run(self) -> None:
        while not self._stop.wait(self.interval):
            self._draw()

    def __enter__(self) -> Progress:
        if self.on:
            self._thread = threading.Thread(target=self._run, name="mdsel-progress", daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            self._thread = None
        if self.drawn:
            self.stream.write("\r" + " " * self.drawn + "\r")
            self.stream.flush()
            self.drawn = 0


__all__ = ["Progress", "make_progress"]
