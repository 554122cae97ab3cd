"""Every ``[unit]`` bracket in a public docstring of the physics core parses as a unit (fluids-style).

The physics core documents units in numpydoc brackets, e.g. "Frequency [Hz]" or ":math:`K_r` [N/m^2]"
(DEVELOPERS.md). This test collects every bracket in the docstring of every public function, class,
method and property of every ``reportgen.models`` module and parses it with pint (``^`` read as ``**``).

Not unit brackets, and therefore skipped before parsing:

* math (``:math:`...``` roles and ``.. math::`` blocks), inline code (double back-quotes) and doctest
  examples with their expected output;
* citations: ``[1]``, ``[2]_`` and the reference list ``.. [1] ...``;
* intervals and lists, i.e. brackets holding a comma, such as ``positions in [0, L] [m]``.

The remaining brackets must parse, except the documented non-unit words in :data:`NON_UNITS`.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
from collections.abc import Iterator

import pint
import pytest

import reportgen.models

#: Brackets that are not units but say what the unit is: "[-]" dimensionless (as numpydoc
#: writes it), "[same unit]" as the inputs (e.g. series stiffness), "[SI]"/"[SI unit of the
#: check]" for the design checks that take any quantity.
NON_UNITS = {"-", "same unit", "SI", "SI unit of the check"}

UREG = pint.UnitRegistry()
_CITATION = re.compile(r"\d+")
_MODULES = sorted(m.name for m in pkgutil.walk_packages(reportgen.models.__path__, "reportgen.models."))


def _prose(doc: str) -> str:
    """The docstring without math blocks, doctest examples and reference lists."""
    kept: list[str] = []
    math_indent: int | None = None
    in_doctest = False
    for line in doc.splitlines():
        text, indent = line.strip(), len(line) - len(line.lstrip())
        if math_indent is not None:
            if not text or indent > math_indent:
                continue
            math_indent = None
        if text.startswith(".. math::"):
            math_indent = indent
            continue
        if text.startswith((">>>", "...")):
            in_doctest = True
            continue
        if in_doctest and text:
            continue  # expected output of the example
        in_doctest = False
        if not text.startswith(".. ["):
            kept.append(line)
    prose = "\n".join(kept)
    prose = re.sub(r":math:`[^`]*`", "", prose)
    prose = re.sub(r"``[^`]*``", "", prose)
    return re.sub(r"\[\d+\]_", "", prose)


def unit_brackets(doc: str) -> list[str]:
    """The brackets of a docstring that must be units."""
    found = re.findall(r"\[([^\[\]\n]*)\]", _prose(doc))
    return [b for b in found if "," not in b and not _CITATION.fullmatch(b) and b not in NON_UNITS]


def _public_docstrings() -> Iterator[tuple[str, str]]:
    for name in _MODULES:
        module = importlib.import_module(name)
        for attr, obj in vars(module).items():
            if attr.startswith("_") or getattr(obj, "__module__", None) != name:
                continue
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            yield f"{name}.{attr}", inspect.getdoc(obj) or ""
            if inspect.isclass(obj):
                for member, value in vars(obj).items():
                    if not member.startswith("_") and (inspect.isfunction(value) or isinstance(value, property)):
                        yield f"{name}.{attr}.{member}", inspect.getdoc(value) or ""


def test_the_scan_sees_the_physics_core():
    # every model module is scanned, and the scan finds the usual units
    assert "reportgen.models.rail" in _MODULES and "reportgen.models.slab_1975.light_damping" in _MODULES
    brackets = {b for _, doc in _public_docstrings() for b in unit_brackets(doc)}
    assert {"Hz", "rad/s", "m^-4", "N/m^2", "N s/m"} <= brackets


def test_the_filter_keeps_units_and_drops_math_citations_and_intervals():
    doc = """Frequency [Hz] of [1], for y in [0, L] [m]; :math:`a [b]` ``c[0]``.

    .. math:: x = [y + z]

    >>> f([1])
    [2]
    """
    assert unit_brackets(doc) == ["Hz", "m"]


_DOCSTRINGS = list(_public_docstrings())


@pytest.mark.parametrize("where, doc", _DOCSTRINGS, ids=[where for where, _ in _DOCSTRINGS])
def test_unit_brackets_parse_with_pint(where, doc):
    bad = []
    for bracket in unit_brackets(doc):
        try:
            UREG.parse_units(bracket.replace("^", "**"))
        except (pint.errors.PintError, AttributeError, TypeError, ValueError, SyntaxError) as exc:
            bad.append(f"[{bracket}]: {type(exc).__name__}")
    assert not bad, f"{where}: " + "; ".join(bad)
