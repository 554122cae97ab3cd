"""The view layer: everything a report template displays, prepared from the results.

Templates only present: they read the results ``r`` (values shown as they are, through
the formatting filters of :mod:`reportgen.report.formatting`) and the view ``v`` built
here, and do no arithmetic, unit conversion, table join, difference column or lookup
(tests/test_templates.py states and checks the rule). Every derived display value —
a quantity in another unit, a Δ column, a row joined from two tables, a highlighted
band — is computed here, in plain Python on the dict form of results.json, so that it
can be read and tested without a template. The scenario model is read here too, only
for its title-block strings and the few inputs a section quotes; templates never see it.
"""

from __future__ import annotations

from typing import Any

#: Feet per metre is exact (international foot): 1 ft = 0.3048 m.
FOOT_M = 0.3048


def head(sc, *, kind: str, title_suffix: str, kicker: str, people: bool = True) -> dict[str, Any]:
    """Title-block strings of a report (base.html.j2): title, scenario name, description and,
    when ``people``, project and author (the sweep report shows neither)."""
    report = sc.report
    return {
        "title": sc.title,
        "name": sc.name,
        "description": sc.description,
        "kind": kind,
        "title_suffix": title_suffix,
        "kicker": kicker,
        "project": report.project if people else None,
        "author": report.author if people else None,
    }
