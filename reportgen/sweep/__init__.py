"""Design sweeps, Monte-Carlo uncertainty and a constrained optimiser (``kind: sweep``).

A sweep file names a base design scenario and varies any of its quantities by
dotted field path (grid axes, Monte-Carlo distributions, optimiser variables).
Every variant is re-validated as a normal design scenario and computed with
``reportgen.compute.compute(..., full=False)`` on the sweep's own frequency grid;
the numbers are the design metrics of :mod:`reportgen.analysis.metrics`.

:mod:`reportgen.kinds` registers the kind by dotted paths into this package;
importing it imports nothing heavy.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from reportgen.results import SweepResults


def compute(
    model: Any, scenario_text: str, *, workers: int | None = None, scheduler: str | None = None, progress: bool = True
) -> SweepResults:
    """Run the sweep; the sweep results contract (docs/results.md, "Sweep results")."""
    from reportgen.results import SweepResults
    from reportgen.sweep.results import compute_sweep

    data = compute_sweep(model, scenario_text, workers=workers, scheduler=scheduler, progress=progress)
    return SweepResults.model_validate(data)


def render(model: Any, results: Any, scenario_text: str, out: Any) -> dict[str, Any]:
    """Render a sweep report from its results (:class:`SweepResults` or their plain data)."""
    from reportgen.sweep.report import render_sweep

    if not isinstance(results, dict):
        results = results.to_data()
    return render_sweep(model, results, scenario_text, out)


def after_load(model: Any, base_dir: Any, located: Any, file: str) -> None:
    from reportgen.sweep.engine import after_load as _after_load

    _after_load(model, base_dir, located, file)
