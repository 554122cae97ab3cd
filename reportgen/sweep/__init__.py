"""Design sweeps, Monte-Carlo uncertainty and a constrained optimiser (``kind: sweep``).

A sweep file names a base design scenario and varies any of its quantities by
dotted field path (grid axes, Monte-Carlo distributions, optimiser variables).
Every variant is re-validated as a normal design scenario and computed with
``reportgen.compute.compute(..., full=False)`` on the sweep's own frequency grid;
the numbers are the design metrics of :mod:`reportgen.analysis.metrics`.

Importing this package registers the kind with :mod:`reportgen.kinds`.
"""

from __future__ import annotations

from reportgen import kinds
from reportgen.sweep.schema import SweepScenario


def compute(model, scenario_text: str, *, workers=None, scheduler=None, progress: bool = True) -> dict:
    """Run the sweep; the sweep results contract (docs/results.md, "Sweep results")."""
    from reportgen.sweep.results import compute_sweep

    return compute_sweep(model, scenario_text, workers=workers, scheduler=scheduler, progress=progress)


def render(model, results: dict, scenario_text: str, out) -> dict:
    from reportgen.sweep.report import render_sweep

    return render_sweep(model, results, scenario_text, out)


def after_load(model, base_dir, located, file) -> None:
    from reportgen.sweep.engine import after_load as _after_load

    _after_load(model, base_dir, located, file)


kinds.register(kinds.Kind("sweep", SweepScenario, compute, render, after_load))
