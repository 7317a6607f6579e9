"""The self-contained HTML page of a report: sections, tables and embedded PNG figures."""

from __future__ import annotations

import base64
import html
import io
import math
from pathlib import Path
from typing import Any

from aostp_bench.optional import require


def pyplot():
    """matplotlib.pyplot on the Agg backend with the report's font sizes."""
    matplotlib = require("matplotlib", "the report's plots", "report")

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 10, "axes.titlesize": 11, "axes.labelsize": 10,
                         "legend.fontsize": 8.5, "xtick.labelsize": 9, "ytick.labelsize": 9})
    return plt


class Page:
    """Figures and tables collected for one HTML page."""

    def __init__(self, title: str, out_dir: Path, *, embed_images: bool = True) -> None:
        """``embed_images``: True, one self-contained page (PNGs inlined as data URIs); False,
        the page links OUT/name.png (half the size where the PNGs are kept beside it, e.g. a
        page checked into docs/results)."""
        self.title = title
        self.embed_images = embed_images
        self.out = Path(out_dir)
        self.out.mkdir(parents=True, exist_ok=True)
        self.items: list[tuple[str, str, str]] = []  # (kind, title, payload)

    def figure(self, fig: Any, name: str, caption: str, note: str = "") -> None:
        """Save ``fig`` as OUT/name.png and embed it; ``note``: a sentence under the image."""
        plt = pyplot()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
        plt.close(fig)
        data = buf.getvalue()
        (self.out / f"{name}.png").write_bytes(data)
        src = (f"data:image/png;base64,{base64.b64encode(data).decode('ascii')}"
               if self.embed_images else f"{name}.png")
        self.items.append(("img", caption, src))
        if note:
            self.items.append(("note", "", f"<p class='note'>{html.escape(note)}</p>"))

    def table(self, caption: str, header: list[str], rows: list[list[Any]],
              html_id: str = "") -> None:
        head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(_cell(c))}</td>" for c in r)
                       + "</tr>" for r in rows)
        ident = f" id='{html.escape(html_id)}'" if html_id else ""
        self.items.append(("table", caption, f"<table{ident}><tr>{head}</tr>{body}</table>"))

    def text(self, caption: str, text: str) -> None:
        self.items.append(("pre", caption, f"<pre>{html.escape(text)}</pre>"))

    def paragraph(self, text: str) -> None:
        """A plain paragraph under the previous item (no heading)."""
        self.items.append(("note", "", f"<p class='note'>{html.escape(text)}</p>"))

    def write(self) -> Path:
        parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>"
                 f"{html.escape(self.title)}</title><style>body{{font-family:sans-serif;"
                 "margin:1em 2em;background:#fff}img{max-width:100%;border:1px solid #ccc}"
                 "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;"
                 "font-size:13px}h2{margin-top:1.5em}p.note{max-width:75em;color:#333;"
                 "font-size:14px}</style></head><body>",
                 f"<h1>{html.escape(self.title)}</h1>"]
        for kind, caption, payload in self.items:
            if caption:
                parts.append(f"<h2>{html.escape(caption)}</h2>")
            if kind == "img":
                parts.append(f"<img alt='{html.escape(caption)}' src='{html.escape(payload)}'>")
            else:
                parts.append(payload)
        parts.append("</body></html>")
        path = self.out / "index.html"
        path.write_text("\n".join(parts), encoding="utf-8")
        return path


def _cell(c: Any) -> str:
    if isinstance(c, bool):
        return "yes" if c else "no"
    if isinstance(c, float):
        return "n/a" if math.isnan(c) else f"{c:.4g}"
    return "" if c is None else str(c)


# -- run data -------------------------------------------------------------------------------------
