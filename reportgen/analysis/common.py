"""Helpers shared by the analyses: frequency grid, SI inputs, support stiffness, damping."""

from __future__ import annotations

from typing import Any

import numpy as np

from reportgen.models import sdof
from reportgen.models.static_track import air_layer_stiffness
from reportgen.scenario import Q, Scenario


def frequency_grid(sc: Scenario) -> np.ndarray:
    """The scenario's frequency grid [Hz]."""
    g = sc.frequency
    if g.spacing == "log":
        return np.geomspace(g.min.si, g.max.si, g.points)
    return np.linspace(g.min.si, g.max.si, g.points)


def scenario_inputs(model, prefix: str = "") -> list[dict[str, Any]]:
    """Every quantity of the scenario as given and in SI, in document order."""
    rows = []
    for name in type(model).model_fields:
        value = getattr(model, name)
        path = f"{prefix}{name}"
        if isinstance(value, Q):
            rows.append({"field": path, "given": value.given, "si": value.si, "si_unit": value.si_unit})
        elif hasattr(type(value), "model_fields"):
            rows.extend(scenario_inputs(value, path + "."))
        elif isinstance(value, list) and value and hasattr(type(value[0]), "model_fields"):
            for i, item in enumerate(value):
                rows.extend(scenario_inputs(item, f"{path}[{i}]."))
        elif isinstance(value, float) and not isinstance(value, bool) and not path.startswith("report."):
            rows.append({"field": path, "given": repr(value), "si": value, "si_unit": "1"})
    return rows


def support_stiffness_per_area(sc: Scenario) -> float:
    """K_s [N/m^3] from whichever description the scenario gives (eq. 2.5b inverted),
    plus the stiffness of an enclosed air layer gamma*p0/d if ``support.air_gap`` is given
    (§2.2 and the footnote of §4 of the 1975 report)."""
    return support_pad_stiffness_per_area(sc) + air_stiffness_per_area(sc)


def air_stiffness_per_area(sc: Scenario) -> float:
    """Stiffness of the enclosed air layer [N/m^3] (0 if no ``support.air_gap``)."""
    gap = sc.track.support.air_gap
    return 0.0 if gap is None else float(air_layer_stiffness(gap.si))


def support_pad_stiffness_per_area(sc: Scenario) -> float:
    """Stiffness of the supports themselves [N/m^3], without entrained air."""
    sup, tr = sc.track.support, sc.track
    m = tr.mass_per_area_si
    if sup.stiffness_per_area is not None:
        return sup.stiffness_per_area.si
    if sup.stiffness_per_length is not None:
        return sup.stiffness_per_length.si / tr.width_si
    if sup.stiffness_per_tie is not None:
        return sup.stiffness_per_tie.si / (tr.ties.length.si * tr.ties.spacing.si)
    if sup.resonance_frequency is not None:
        return m * (2.0 * np.pi * sup.resonance_frequency.si) ** 2
    f0 = float(sdof.resonance_from_static_deflection(sup.static_deflection.si))
    return m * (2.0 * np.pi * f0) ** 2


def damping_on_grid(sc: Scenario, f: np.ndarray, f0: float) -> tuple[str, np.ndarray]:
    """Support damping on the grid: ('solid', loss factor) or ('viscous', damping ratio).

    Tables (§4) are interpolated linearly in log-frequency, constant outside.
    """
    d = sc.track.support.damping
    if d.loss_factor is not None:
        return "solid", np.full_like(f, d.loss_factor)
    if d.damping_ratio is not None:
        return "viscous", np.full_like(f, d.damping_ratio)
    tf = np.log([p.frequency.si for p in d.table])
    if d.table[0].loss_factor is not None:
        return "solid", np.interp(np.log(f), tf, [p.loss_factor for p in d.table])
    return "viscous", np.interp(np.log(f), tf, [p.damping_ratio for p in d.table])


def sdof_transmissibility(kind: str, f, f0, damping):
    if kind == "solid":
        return sdof.transmissibility_solid(f, f0, damping)
    return sdof.transmissibility_viscous(f, f0, damping)


def as_list(a) -> list[float]:
    return [float(x) for x in np.asarray(a, dtype=float).ravel()]


