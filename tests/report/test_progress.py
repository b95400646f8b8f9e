"""The progress line of a whole command (mdsel.report.progress.Progress)."""

import io
import time

from mdsel.report.progress import Progress


class Tty(io.StringIO):
    def isatty(self):
        return True


def wait_for(stream, text, timeout=5.0):
    end = time.monotonic() + timeout
    while text not in stream.getvalue() and time.monotonic() < end:
        time.sleep(0.01)
    return text in stream.getvalue()


def test_a_phase_without_counts_is_shown_then_the_bar_then_erased():
    """Issue 21: the MGDB robot case was silent 9 s (loading, the optimiser) before its bar
    appeared at 87 %. Now a phase that reports nothing shows its name and seconds."""
    out = Tty()
    with Progress(True, "scoring pairs", stream=out, delay=0.0, interval=0.01) as bar:
        bar.phase("reading the case and catalogs")
        assert wait_for(out, "reading the case and catalogs …  0 s")
        bar(25, 100)
        assert wait_for(out, "scoring pairs [" + "#" * 8 + "." * 22 + "]  25 %  25/100")
    text = out.getvalue()
    last = text.rsplit("\r", 2)
    assert last[-1] == "" and last[-2].strip() == ""  # the line is erased at the end
    assert "\n" not in text


def test_nothing_is_drawn_when_disabled_or_not_a_terminal():
    for enabled, stream in ((False, Tty()), (True, io.StringIO())):
        with Progress(enabled, stream=stream, delay=0.0, interval=0.01) as bar:
            bar.phase("reading")
            bar(1, 2)
            time.sleep(0.05)
        assert stream.getvalue() == ""


def test_the_line_counts_seconds_of_its_phase():
    bar = Progress(False)
    bar.phase("searching the theoretical optimum")
    assert bar.line(bar.phase_start + 3.2) == "searching the theoretical optimum …  3 s"
    bar(0, 0)  # an empty total shows an empty bar, no division by zero
    assert "  0 %  0/0" in bar.line(time.monotonic())
