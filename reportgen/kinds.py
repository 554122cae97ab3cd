"""Scenario kinds: what each ``kind:`` of scenario file is, computes and renders.

``design`` (one track design; reportgen.compute / reportgen.report.render) is
built in. Other kinds live in their own packages and register here:
``comparison`` (reportgen.comparison) and ``sweep`` (reportgen.sweep), when
present.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable


def _no_after_load(model, base_dir: Path, located, file: str) -> None:
    return None


@dataclass(frozen=True)
class Kind:
    """One kind of scenario.

    model : the pydantic model of the file (its ``kind`` field is a Literal)
    compute : (model, scenario_text) -> results dict (the results.json contract)
    render : (model, results, scenario_text, out_dir) -> summary dict
    after_load : (model, base_dir, located, file) -> None; resolves and validates
        referenced files, raising ScenarioError with a location
    """

    name: str
    model: type
    compute: Callable[[Any, str], dict]
    render: Callable[[Any, dict, str, Path], dict]
    after_load: Callable = _no_after_load


KINDS: dict[str, Kind] = {}


def register(kind: Kind) -> None:
    KINDS[kind.name] = kind


def _design() -> None:
    from reportgen.compute import compute
    from reportgen.report.render import render_report
    from reportgen.scenario import Scenario

    register(Kind("design", Scenario, compute, render_report))


_design()
for _module in ("reportgen.comparison", "reportgen.sweep"):
    try:
        importlib.import_module(_module)
    except ModuleNotFoundError as exc:  # the package is not there (yet)
        if exc.name != _module:
            raise
