"""Sweep results -> report.html, report.pdf, results.json, figures/*.svg, data/*.csv
(written atomically, like a design report)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from reportgen.report import pipeline, view
from reportgen.sweep import figures as sfig
from reportgen.sweep.figures import short


def sections_for(r: dict) -> list[dict]:
    s = [{"id": "summary", "title": "Sweep summary"}, {"id": "definition", "title": "Sweep definition"}]
    if "grid" in r:
        s.append({"id": "grid", "title": "Grid sweep"})
    if r.get("sensitivity", {}).get("rows"):
        s.append({"id": "sensitivity", "title": "Sensitivities"})
    if "montecarlo" in r:
        s.append({"id": "montecarlo", "title": "Monte-Carlo uncertainty"})
    if "optimisation" in r:
        s.append({"id": "optimum", "title": "Constrained optimum"})
    s.append({"id": "provenance", "title": "Provenance"})
    for i, sec in enumerate(s, start=1):
        sec["number"] = str(i)
    return s


def _unit(u: str) -> str:
    return "" if u == "1" else u


def sweep_view(sc, r: dict) -> dict[str, Any]:
    """The sweep report's view (reportgen.report.view)."""
    return {"head": view.head(sc, kind="sweep", title_suffix="floating-track design sweep", kicker="design sweep",
                              people=False)}


def render_html(sc, r: dict, figs: list, scenario_text: str, *, for_pdf: bool) -> str:
    env = pipeline.template_env({"short": short, "unit": _unit})
    css = pipeline.stylesheet(sc.report.paper, for_pdf=for_pdf, extra=["sweep/sweep.css"])
    best_grid = None
    if "grid" in r:
        m = r["metrics"][0]
        sign = 1 if r["metric_info"][m]["better"] != "higher" else -1
        ok = [s for s in r["grid"]["samples"] if s["metrics"] and s["metrics"].get(m) is not None and s["metrics"]["all_checks_passed"] == 1]
        if ok:
            best_grid = min(ok, key=lambda s: (sign * s["metrics"][m], s["index"]))
    return env.get_template("sweep/report.html.j2").render(
        r=r, v=sweep_view(sc, r), figures={f.id: f for f in figs}, figure_list=figs, sections=sections_for(r), css=css,
        for_pdf=for_pdf, date=pipeline.report_date(sc), scenario_text=scenario_text, best_grid=best_grid)


def render_sweep(sc, results: dict, scenario_text: str, out: Path) -> dict[str, Any]:
    """Render every output of the sweep into ``out`` atomically (base.yaml: the base design as read)."""
    figs = sfig.build_all(results)
    return pipeline.publish(out, render_html=lambda for_pdf: render_html(sc, results, figs, scenario_text, for_pdf=for_pdf),
                            figures=figs, results=results, scenario_text=scenario_text,
                            copies={"base.yaml": sc._plan.base_text})
