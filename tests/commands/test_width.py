"""Every line of every shipped case's full text report, default and --verbose, fits 100
terminal columns (issue 21: 18 of the 52 lines of `mdsel machine cases/ima.yaml` did not).

Two quick cases run always; the others take 5-30 s each and are marked slow."""

from pathlib import Path

import pytest

from tests.commands.cli_helpers import run

CASES = Path(__file__).resolve().parents[2] / "cases"
WIDTH = 100
QUICK = {"yaskawa_ballscrew_feed", "winch_phase_3000"}
MACHINES = {"ima", "ima_br", "ima_pool"}


def shipped():
    for path in sorted(CASES.glob("*.yaml")):
        if path.stem == "ima_axes":  # the axes of ima.yaml, not a case
            continue
        marks = () if path.stem in QUICK else (pytest.mark.slow,)
        yield pytest.param(path, marks=marks, id=path.stem)


@pytest.mark.parametrize("path", list(shipped()))
def test_every_line_of_the_text_report_fits_100_columns(capsys, path):
    command = "machine" if path.stem in MACHINES else "axis"
    for extra in ((), ("--verbose",)):
        code, out, err = run(capsys, command, path, *extra)
        assert code == 0, err
        assert "Warning" not in err, err
        long = [line for line in out.splitlines() if len(line) > WIDTH]
        assert not long, (path.stem, extra, long)
