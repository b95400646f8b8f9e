"""The HTML report: real tables (headers from the glossary), one section per axis and one
for the machine, charts embedded as base64 PNG (self-contained), responsive and printable.
Formats results and figures it is given; computes nothing."""

from __future__ import annotations

import base64
import html
import io

import pandas as pd

from mdsel.outdir import HTML_MARK
from mdsel.report.glossary import NOT_APPLICABLE, NOT_GIVEN
from mdsel.report.text import columns_shown

CSS = """
:root { --ink: #1b1f24; --muted: #5b6470; --rule: #d8dde3; --band: #f4f6f8; }
* { box-sizing: border-box; }
body { font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
       color: var(--ink); margin: 0 auto; padding: 1rem; max-width: 68rem; }
h1 { font-size: 1.45rem; margin: .3rem 0 .2rem; }
h2 { font-size: 1.2rem; margin-top: 2rem; border-bottom: 2px solid var(--rule); }
h3 { font-size: 1rem; margin: 1.2rem 0 .4rem; }
p.meta, figcaption, .note { color: var(--muted); font-size: .9rem; }
nav a { margin-right: .8rem; white-space: nowrap; }
.scroll { overflow-x: auto; -webkit-overflow-scrolling: touch; margin: .4rem 0 1rem; }
table { border-collapse: collapse; font-size: .88rem; font-variant-numeric: tabular-nums; }
th, td { padding: .25rem .6rem; border-bottom: 1px solid var(--rule); text-align: left;
         white-space: nowrap; }
th { background: var(--band); font-weight: 600; }
td.num { text-align: right; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: .15rem 1rem; }
dl.facts dt { color: var(--muted); } dl.facts dd { margin: 0; }
figure { margin: 1rem 0; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--rule); }
.est { border-left: 3px solid #c9a227; padding: .2rem .7rem; background: #fffbea; }
.bad { border-left: 3px solid #b3261e; padding: .2rem .7rem; background: #fdeceb; }
@media (max-width: 40rem) {
  body { font-size: 14px; padding: .6rem; }
  dl.facts { grid-template-columns: 1fr; } dl.facts dt { margin-top: .4rem; }
}
@media print {
  body { max-width: none; font-size: 10pt; padding: 0; }
  nav { display: none; }
  .scroll { overflow: visible; }
  section, figure, table { break-inside: avoid; }
  h2 { break-before: page; } section:first-of-type h2 { break-before: auto; }
  a { color: inherit; text-decoration: none; }
}
"""


def esc(x) -> str:
    return html.escape(str(x))


def table(df: pd.DataFrame, keys, caption: str = "") -> str:
    """A glossary-headed table; numbers right-aligned at 4 significant digits."""
    cols = columns_shown(df, keys)
    if not cols or not len(df):
        return "<p class='note'>(none)</p>"
    head = "".join(f"<th scope='col'>{esc(h)}</th>" for h, _, _ in cols)
    rows = []
    for i in range(len(df)):
        cells = "".join(
            f"<td class='num'>{esc(c[i])}</td>" if num else f"<td>{esc(c[i])}</td>"
            for _, c, num in cols
        )
        rows.append(f"<tr>{cells}</tr>")
    cap = f"<caption>{esc(caption)}</caption>" if caption else ""
    return (
        f"<div class='scroll'><table>{cap}<thead><tr>{head}</tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table></div>"
    )


def facts(items: list[tuple[str, str]]) -> str:
    """A short definition list (label → already formatted value)."""
    body = "".join(f"<dt>{esc(k)}</dt><dd>{esc(v)}</dd>" for k, v in items)
    return f"<dl class='facts'>{body}</dl>"


def paragraphs(lines: list[str], cls: str = "") -> str:
    if not lines:
        return ""
    c = f" class='{cls}'" if cls else ""
    return f"<div{c}>" + "".join(f"<p>{esc(x)}</p>" for x in lines) + "</div>"


def png_data(fig_or_bytes, dpi: int = 110) -> str:
    """A data: URI of a matplotlib figure (closed afterwards) or of PNG bytes."""
    if isinstance(fig_or_bytes, bytes | bytearray):
        data = bytes(fig_or_bytes)
    else:
        import matplotlib.pyplot as plt

        buf = io.BytesIO()
        fig_or_bytes.savefig(buf, format="png", dpi=dpi)
        plt.close(fig_or_bytes)
        data = buf.getvalue()
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def figure(fig_or_bytes, caption: str, fig_id: str = "") -> str:
    idattr = f" id='{esc(fig_id)}'" if fig_id else ""
    return (
        f"<figure{idattr}><img alt='{esc(caption)}' src='{png_data(fig_or_bytes)}'>"
        f"<figcaption>{esc(caption)}</figcaption></figure>"
    )


def section(sec_id: str, title: str, body: str) -> str:
    return f"<section id='{esc(sec_id)}'><h2>{esc(title)}</h2>{body}</section>"


def page(
    title: str, subtitle: str, sections: list[tuple[str, str, str]], files=(), css: str = ""
) -> str:
    """The whole document: ``sections`` are (id, title, body html)."""
    nav = "".join(f"<a href='#{esc(i)}'>{esc(t)}</a>" for i, t, _ in sections)
    body = "".join(section(i, t, b) for i, t, b in sections)
    marks = (
        f"Marks: {NOT_APPLICABLE} = not applicable, {NOT_GIVEN} = not given by the catalog, "
        "~ = rests on estimated catalog values. Symbols and units: docs/glossary.md."
    )
    foot = f"<p class='note'>Files beside this report: {esc(', '.join(files))}</p>" if files else ""
    return (
        f"<!doctype html><html lang='en'><head><meta charset='utf-8'>{HTML_MARK}"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{esc(title)}</title><style>{CSS}{css}</style></head><body>"
        f"<header><h1>{esc(title)}</h1><p class='meta'>{esc(subtitle)}</p>"
        f"<p class='note'>{esc(marks)}</p><nav>{nav}</nav></header>"
        f"<main>{body}</main>{foot}</body></html>"
    )


__all__ = ["facts", "figure", "page", "paragraphs", "png_data", "section", "table"]
