"""A tiny progress bar on stderr for long work (no dependency).

``make_progress(enabled)`` returns a callable ``progress(done, total)``. It draws only when
``enabled`` (the CLI passes ``not args.json``) and the stream is an interactive terminal,
waits ``delay`` seconds before drawing anything (short work shows no bar), redraws at most
every ``interval`` seconds and erases its line when ``done >= total``, so that what is
printed next starts on a clean line. Otherwise it is a no-op.
"""

from __future__ import annotations

import sys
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


__all__ = ["make_progress"]
