"""``kind: comparison``: several design scenarios side by side (issue 4).

Importing this package registers the kind with :mod:`reportgen.kinds`.
"""

from __future__ import annotations

from reportgen import kinds
from reportgen.comparison.compute import compute
from reportgen.comparison.render import render_comparison
from reportgen.comparison.schema import Comparison, after_load

kinds.register(kinds.Kind("comparison", Comparison, compute, render_comparison, after_load))
