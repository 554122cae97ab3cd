"""``kind: comparison``: several design scenarios side by side (issue 4).

:mod:`reportgen.kinds` registers the kind by dotted paths into this package;
importing it imports nothing heavy.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


def render(model: Any, results: Any, scenario_text: str, out: Path) -> dict:
    """Render a comparison from its typed results (:class:`reportgen.results.ComparisonResults`)."""
    from reportgen.comparison.render import render_comparison

    return render_comparison(model, results.to_data(), scenario_text, out)
