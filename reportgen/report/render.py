"""Results -> HTML (Jinja2) and PDF (WeasyPrint), written atomically.

``render_report`` writes, into a temporary directory beside ``OUT`` that is
moved into place only when complete::

    OUT/report.html      self-contained (inline SVG figures and CSS)
    OUT/report.pdf       WeasyPrint, paged, with TOC and running header
    OUT/results.json     the results contract (docs/results.md)
    OUT/figures/*.svg    every figure
    OUT/data/*.csv       the data of every figure
    OUT/scenario.yaml    the scenario as read (byte for byte)

Byte-identical output for the same scenario and version: no clocks, no random
ids, fixed fonts (matplotlib's bundled DejaVu Sans, pinned with matplotlib),
and SOURCE_DATE_EPOCH for any date shown.
"""

from __future__ import annotations

import base64
import contextlib
import datetime as _dt
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Iterator

import jinja2
import matplotlib

from reportgen.report import figures as figmod
from reportgen.report import formatting

MARKER = ".reportgen-output"
TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"

#: Fixed timestamp for font subsets (fontTools writes head.modified) when
#: SOURCE_DATE_EPOCH is not set: 2000-01-01T00:00:00Z.
DEFAULT_EPOCH = "946684800"


class OutputError(Exception):
    """The output directory cannot be written."""


def results_json(results: dict) -> str:
    """Canonical JSON text of the results (stable key order, no NaN)."""
    return json.dumps(results, indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def report_date(sc) -> str:
    """Date shown on the title block: scenario's report.date, else SOURCE_DATE_EPOCH, else ''."""
    if sc.report.date:
        return sc.report.date
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.strip().isdigit():
        return _dt.datetime.fromtimestamp(int(epoch), tz=_dt.timezone.utc).date().isoformat()
    return ""


def _env() -> jinja2.Environment:
    if not TEMPLATE_DIR.is_dir():  # pragma: no cover - broken install
        raise OutputError(f"templates not found at {TEMPLATE_DIR}")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        autoescape=jinja2.select_autoescape(["html", "j2"]),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["num"] = formatting.num
    env.filters["db"] = formatting.db
    env.filters["hz"] = formatting.hz
    env.filters["sci"] = formatting.sci
    env.filters["passfail"] = formatting.passfail
    env.filters["qty"] = formatting.qty
    env.filters["b64"] = lambda text: base64.b64encode(text.encode("utf-8")).decode("ascii")
    return env


def _font_css() -> str:
    ttf = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
    faces = [
        ("DejaVuSans.ttf", "normal", "normal"),
        ("DejaVuSans-Bold.ttf", "bold", "normal"),
        ("DejaVuSans-Oblique.ttf", "normal", "italic"),
        ("DejaVuSans-BoldOblique.ttf", "bold", "italic"),
    ]
    css = []
    for fname, weight, style in faces:
        css.append(f"@font-face {{ font-family: 'Report Sans'; src: url('{(ttf / fname).as_uri()}');"
                   f" font-weight: {weight}; font-style: {style}; }}")
    css.append(f"@font-face {{ font-family: 'Report Mono'; src: url('{(ttf / 'DejaVuSansMono.ttf').as_uri()}'); }}")
    return "\n".join(css)


def sections_for(results: dict) -> list[dict[str, str]]:
    """Report sections in order (id, title, template) for the models present."""
    s = [
        {"id": "summary", "title": "Design summary", "template": "sections/summary.html.j2"},
        {"id": "inputs", "title": "Inputs", "template": "sections/inputs.html.j2"},
    ]
    if "sdof" in results["models"]:
        s.append({"id": "sdof", "title": "Single-degree-of-freedom model", "template": "sections/sdof.html.j2"})
    if "floating_slab" in results["models"]:
        s.append({"id": "slab", "title": "Full floating-slab model", "template": "sections/slab.html.j2"})
    if "floating_ties" in results["models"]:
        s.append({"id": "ties", "title": "Floating-tie model", "template": "sections/ties.html.j2"})
    if results.get("excitation"):
        s.append({"id": "excitation", "title": "Micro-roughness excitation", "template": "sections/excitation.html.j2"})
    if results.get("static"):
        s.append({"id": "static", "title": "Static design checks", "template": "sections/static.html.j2"})
    if "passage" in results:
        s.append({"id": "passage", "title": "Train passage frequencies", "template": "sections/passage.html.j2"})
    if "field" in results["models"]:
        s.append({"id": "field", "title": "Field case", "template": "sections/field.html.j2"})
    s.append({"id": "checks", "title": "Design checks", "template": "sections/checks.html.j2"})
    s.append({"id": "provenance", "title": "Provenance", "template": "sections/provenance.html.j2"})
    for i, sec in enumerate(s, start=1):
        sec["number"] = str(i)
    return s


def render_html(sc, results: dict, figs: list, scenario_text: str, *, for_pdf: bool) -> str:
    """The report as HTML. ``for_pdf`` adds the paged-media stylesheet and fonts."""
    env = _env()
    css = (TEMPLATE_DIR / "report.css").read_text(encoding="utf-8")
    if for_pdf:
        css = _font_css() + "\n" + css + "\n" + (TEMPLATE_DIR / "print.css").read_text(encoding="utf-8")
        css = css.replace("__PAPER__", "A4" if sc.report.paper == "A4" else "letter")
    tmpl = env.get_template("report.html.j2")
    return tmpl.render(
        sc=sc,
        r=results,
        figures={f.id: f for f in figs},
        figure_list=figs,
        sections=sections_for(results),
        css=css,
        for_pdf=for_pdf,
        date=report_date(sc),
        scenario_text=scenario_text,
    )


@contextlib.contextmanager
def _fixed_font_epoch() -> Iterator[None]:
    had = "SOURCE_DATE_EPOCH" in os.environ
    if not had:
        os.environ["SOURCE_DATE_EPOCH"] = DEFAULT_EPOCH
    try:
        yield
    finally:
        if not had:
            os.environ.pop("SOURCE_DATE_EPOCH", None)


def render_pdf(html: str) -> bytes:
    """WeasyPrint PDF bytes, deterministic (no identifier, fixed font timestamps)."""
    import weasyprint

    with _fixed_font_epoch():
        return weasyprint.HTML(string=html, base_url=str(TEMPLATE_DIR)).write_pdf(pdf_identifier=False)


def _check_out(out: Path) -> None:
    if out.exists():
        if not out.is_dir():
            raise OutputError(f"{out}: exists and is not a directory")
        if any(out.iterdir()) and not (out / MARKER).exists():
            raise OutputError(f"{out}: exists, is not empty and is not a reportgen output directory; refusing to replace it")


@contextlib.contextmanager
def atomic_directory(out: Path) -> Iterator[Path]:
    """Yield a temporary directory beside ``out``; move it to ``out`` on success.

    On any exception (including KeyboardInterrupt / SystemExit from a signal)
    the temporary directory is removed and a previous ``out`` is untouched.
    """
    out = Path(out)
    _check_out(out)
    parent = out.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=parent))
    try:
        yield tmp
        (tmp / MARKER).write_text("reportgen output directory; replaced as a whole on each run\n", encoding="utf-8")
        os.chmod(tmp, 0o755)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=parent))
            os.rename(out, old / "x")
            os.rename(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    """Write a file via a temporary file in the same directory and os.replace."""
    path = Path(path)
    parent = path.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.tmp-", dir=parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def render_report(sc, results: dict, scenario_text: str, out: Path) -> dict[str, Any]:
    """Render every output of a report into ``out`` atomically. Returns a summary."""
    figs = figmod.build_all(results)
    html = render_html(sc, results, figs, scenario_text, for_pdf=False)
    pdf = render_pdf(render_html(sc, results, figs, scenario_text, for_pdf=True))
    with atomic_directory(out) as tmp:
        (tmp / "figures").mkdir()
        (tmp / "data").mkdir()
        for f in figs:
            (tmp / "figures" / f"{f.id}.svg").write_text(f.svg, encoding="utf-8", newline="\n")
            (tmp / "data" / f"{f.id}.csv").write_text(f.csv(), encoding="utf-8", newline="\n")
        (tmp / "report.html").write_text(html, encoding="utf-8", newline="\n")
        (tmp / "report.pdf").write_bytes(pdf)
        (tmp / "results.json").write_text(results_json(results), encoding="utf-8", newline="\n")
        (tmp / "scenario.yaml").write_bytes(scenario_text.encode("utf-8"))
    return {"out": str(out), "figures": len(figs)}
