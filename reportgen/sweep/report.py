"""Sweep results -> report.html, report.pdf, results.json, figures/*.svg, data/*.csv
(written atomically, like a design report)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from reportgen.report.render import (TEMPLATE_DIR, _env, _font_css, atomic_directory, render_pdf, report_date,
                                     results_json)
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


def render_html(sc, r: dict, figs: list, scenario_text: str, *, for_pdf: bool) -> str:
    env = _env()
    env.filters["short"] = short
    env.filters["unit"] = _unit
    css = (TEMPLATE_DIR / "report.css").read_text(encoding="utf-8")
    if for_pdf:
        css = _font_css() + "\n" + css + "\n" + (TEMPLATE_DIR / "print.css").read_text(encoding="utf-8")
        css = css.replace("__PAPER__", "A4" if sc.report.paper == "A4" else "letter")
    css += "\n" + (TEMPLATE_DIR / "sweep" / "sweep.css").read_text(encoding="utf-8")
    best_grid = None
    if "grid" in r:
        m = r["metrics"][0]
        sign = 1 if r["metric_info"][m]["better"] != "higher" else -1
        ok = [s for s in r["grid"]["samples"] if s["metrics"] and s["metrics"].get(m) is not None and s["metrics"]["all_checks_passed"] == 1]
        if ok:
            best_grid = min(ok, key=lambda s: (sign * s["metrics"][m], s["index"]))
    return env.get_template("sweep/report.html.j2").render(
        sc=sc, r=r, figures={f.id: f for f in figs}, figure_list=figs, sections=sections_for(r), css=css,
        for_pdf=for_pdf, date=report_date(sc), scenario_text=scenario_text, best_grid=best_grid)


def render_sweep(sc, results: dict, scenario_text: str, out: Path) -> dict[str, Any]:
    figs = sfig.build_all(results)
    html = render_html(sc, results, figs, scenario_text, for_pdf=False)
    pdf = render_pdf(render_html(sc, results, figs, scenario_text, for_pdf=True))
    plan = sc._plan
    with atomic_directory(Path(out)) as tmp:
        (tmp / "figures").mkdir()
        (tmp / "data").mkdir()
        for f in figs:
            (tmp / "figures" / f"{f.id}.svg").write_text(f.svg, encoding="utf-8", newline="\n")
            (tmp / "data" / f"{f.id}.csv").write_text(f.csv(), encoding="utf-8", newline="\n")
        (tmp / "report.html").write_text(html, encoding="utf-8", newline="\n")
        (tmp / "report.pdf").write_bytes(pdf)
        (tmp / "results.json").write_text(results_json(results), encoding="utf-8", newline="\n")
        (tmp / "scenario.yaml").write_bytes(scenario_text.encode("utf-8"))
        (tmp / "base.yaml").write_bytes(plan.base_text.encode("utf-8"))
    return {"out": str(out), "figures": len(figs)}
