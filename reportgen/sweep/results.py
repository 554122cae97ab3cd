"""The sweep results dictionary (results.json of a sweep report)."""

from __future__ import annotations

from typing import Any

import numpy as np

import reportgen
from reportgen.analysis.metrics import METRICS
from reportgen.scenario import sha256_text

SWEEP_RESULTS_SCHEMA_VERSION = 1


def sweep_frequency_hz(model: Any) -> list[float]:
    g = model.frequency
    f = np.geomspace(g.min.si, g.max.si, g.points) if g.spacing == "log" else np.linspace(g.min.si, g.max.si, g.points)
    return [float(x) for x in f]


def compute_sweep(
    model: Any, scenario_text: str, *, workers: int | None = None, scheduler: str | None = None, progress: bool = True
) -> dict[str, Any]:
    from reportgen.compute import software_versions
    from reportgen.sweep.engine import run_sweep
    from reportgen.sweep.execution import runner_for

    with runner_for(model, workers=workers, scheduler=scheduler, progress=progress) as runner:
        body = run_sweep(model, runner)
        n = runner.n_evaluated
    return {
        "schema_version": SWEEP_RESULTS_SCHEMA_VERSION,
        "kind": "sweep",
        "scenario": {"name": model.name, "title": model.title, "sha256": sha256_text(scenario_text)},
        "software": {"version": reportgen.__version__, "versions": software_versions()},
        "frequency_hz": sweep_frequency_hz(model),
        "metrics": list(model.metrics),
        "metric_info": {k: {"unit": u, "description": d, "better": b} for k, (u, d, b) in METRICS.items()},
        "n_designs": n,
        **body,
    }
