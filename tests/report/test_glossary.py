"""Every header and symbol the reports print is in the glossary, and docs/glossary.md is
the glossary as the code holds it."""

import re
from pathlib import Path

import pandas as pd
import pytest

from mdsel.cli import main
from mdsel.report import machine, text
from mdsel.report.glossary import GLOSSARY, header, markdown, parse_header, term
from mdsel.report.text import glossary_table

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
SYMBOLS = {t.symbol for t in GLOSSARY.values()}


def test_docs_glossary_is_generated_from_the_code():
    text = (ROOT / "docs" / "glossary.md").read_text()
    assert text == markdown() + "\n", "run: python tools/make_glossary.py"


def test_symbols_are_unique_and_headers_round_trip():
    assert len(SYMBOLS) == len(GLOSSARY)
    for key, t in GLOSSARY.items():
        for u in t.units or (None,):
            assert parse_header(header(key, u)) == (t, u)


def test_unknown_keys_and_units_are_refused():
    with pytest.raises(KeyError, match="not in the glossary"):
        glossary_table(pd.DataFrame({"opt_M_n": [1.0]}), ["opt_M_n"])
    with pytest.raises(ValueError, match="not shown in"):
        header("energy_J", "N m")
    with pytest.raises(KeyError):
        parse_header("opt_M_n")


@pytest.mark.parametrize(
    "columns",
    [
        text.PAIR_TABLE_COLUMNS,
        machine.AXIS_COLUMNS,
        machine.SHORTLIST_COLUMNS,
        machine.TRADEOFF_COLUMNS,
    ],
)
def test_report_columns_are_glossary_keys(columns):
    for key in columns:
        term(key)


def _headers_after(text: str, titles: list[str]) -> list[list[str]]:
    lines = text.splitlines()
    out = []
    for i, line in enumerate(lines):
        if any(line.startswith(t) for t in titles):
            out.append(re.split(r"\s{2,}", lines[i + 1].strip()))
    return out


def _symbols_in_sentences(text: str) -> set[str]:
    """The names written as 'NAME = value' (a unit before '=' belongs to the value)."""
    found = set()
    for m in re.finditer(r"(\S+) (\S+) = ", text):
        before, name = m.group(1), m.group(2).lstrip("(").rstrip(",")
        if not re.fullmatch(r"[-0-9.e+]+", before):
            found.add(name)
    for m in re.finditer(r"^\s*(\S+) = ", text, re.M):
        found.add(m.group(1))
    return found


@pytest.mark.parametrize(
    ("argv", "titles"),
    [
        (["axis", CASES / "winch_phase_3000.yaml"], ["shortlist", "nearest the optimum"]),
        (
            ["machine", CASES / "ima.yaml", "--max-units", "3"],
            ["details — per axis", "trade-off", "shortlist"],
        ),
        (["evaluate", CASES / "winch_phase_2000.yaml", "--motor", "M2", "--reducer", "R6"], []),
    ],
)
def test_printed_headers_and_symbols_are_in_the_glossary(capsys, argv, titles):
    assert main([str(a) for a in argv]) == 0
    text = capsys.readouterr().out
    tables = _headers_after(text, titles)
    assert len(tables) == len(titles)
    for cells in tables:
        for cell in cells:
            parse_header(cell)
    unknown = _symbols_in_sentences(text) - SYMBOLS
    assert not unknown, f"symbols printed but not in the glossary: {unknown}"
    for old in ("opt_M_n", "opt_beta", "None", "e-1", "nan", "inf"):
        assert not re.search(rf"\b{re.escape(old)}", text), old
    assert "{'" not in text  # no dict repr


def test_every_check_has_words_and_a_remedy():
    from mdsel.model.limits import LIMITS
    from mdsel.report.words import REMEDY

    for name in LIMITS:
        assert GLOSSARY[name].section == "checks", name
        assert name in REMEDY, name
