"""Static design checks (§4): rail deflection and bending stress under the train,
mass for a target resonance, support stiffness with entrained air."""

from __future__ import annotations

from typing import Any

import numpy as np

from reportgen.analysis.common import air_stiffness_per_area, support_pad_stiffness_per_area
from reportgen.analysis.params import rail_parameters, slab_parameters
from reportgen.models import static_track
from reportgen.scenario import Scenario

#: Distances from a wheel at which the single-load influence lines are tabulated,
#: in units of the rail's characteristic length 1/beta (Hetenyi): w(x) < 1e-4 w(0) beyond 10/beta.
INFLUENCE_EXTENT = 12.0


def _influence(sc: Scenario):
    """Single-wheel influence lines w(x)/P [m/N] and M(x)/P [m] of one rail, and a label."""
    rail = rail_parameters(sc)
    if sc.track.system == "floating_ties":
        t = sc.track.ties
        k_pad = support_pad_stiffness_per_area(sc) * t.length.si * t.spacing.si
        k = float(static_track.floating_tie_foundation_modulus(rail.fastener_stiffness, k_pad, t.spacing.si))
        beta = float(static_track.winkler_beta(rail.bending_stiffness, k))
        x = np.linspace(0.0, INFLUENCE_EXTENT / beta, 600)
        w = static_track.winkler_deflection(x, 1.0, rail.bending_stiffness, k)
        m = static_track.winkler_moment(x, 1.0, rail.bending_stiffness, k)
        return x, w, m, ("rail on fastener and tie pad in series (Hetényi beam on elastic foundation); "
                         "each rail carries half the pad of a tie"), {"foundation_modulus_n_per_m2": k, "beta_per_m": beta}
    slab = slab_parameters(sc)
    k_s = slab.support_stiffness
    # two-layer model: rail on fasteners on a slab beam (D L) on its supports; each rail acts on half the slab
    beta = float(static_track.winkler_beta(rail.bending_stiffness, rail.fastener_stiffness))
    x = np.linspace(0.0, INFLUENCE_EXTENT / beta * 4.0, 800)
    args = (rail.bending_stiffness, rail.fastener_stiffness, slab.bending_stiffness, slab.width, k_s)
    w = static_track.two_layer_rail_deflection(x, 1.0, *args)
    m = static_track.two_layer_rail_moment(x, 1.0, *args)
    return x, w, m, ("two-layer model: rail on fasteners on the slab as a beam (D L) on its supports; "
                     "each rail acts on half the slab width"), {"beta_rail_on_fasteners_per_m": beta}


def compute_static(sc: Scenario, resonance_hz: float) -> dict[str, Any] | None:
    """Rail deflection and stress under the scenario's train; None without rail, train or axle load."""
    out: dict[str, Any] = {"checks": []}
    ks_air = air_stiffness_per_area(sc)
    out["support"] = {"pad_stiffness_per_area_n_per_m3": support_pad_stiffness_per_area(sc),
                      "air_stiffness_per_area_n_per_m3": ks_air}
    width = sc.track.width_si
    if sc.limits.target_resonance is not None and width is not None:
        k_len = (support_pad_stiffness_per_area(sc) + ks_air) * width
        out["mass_per_length_for_target_kg_per_m"] = float(static_track.mass_for_resonance(k_len, sc.limits.target_resonance.si))
        out["target_resonance_hz"] = sc.limits.target_resonance.si
        out["mass_per_length_kg_per_m"] = sc.track.mass_per_area_si * width
    t = sc.train
    if sc.track.rail is None or t is None or t.axle_load is None:
        return out if len(out) > 2 else None
    x, w1, m1, model, extra = _influence(sc)
    pos = static_track.axle_positions(t.axle_spacing.si, t.truck_centres_si, t.car_length.si, t.cars)
    wheel = 0.5 * t.axle_load.si
    grid = np.union1d(np.linspace(pos[0] - x[-1], pos[-1] + x[-1], 4001), pos)
    d = np.abs(grid[:, None] - pos[None, :])
    inside = d <= x[-1]
    w = wheel * np.where(inside, np.interp(d, x, w1), 0.0).sum(axis=1)
    m = wheel * np.where(inside, np.interp(d, x, m1), 0.0).sum(axis=1)
    i = int(np.argmax(w))
    out.update({
        "model": model, **extra,
        "wheel_load_n": wheel, "axle_positions_m": [float(p) for p in pos],
        "max_rail_deflection_m": float(w[i]), "x_max_deflection_m": float(grid[i]),
        "single_wheel_deflection_m": float(wheel * w1[0]),
        "max_sagging_moment_n_m": float(m.max()), "max_hogging_moment_n_m": float(m.min()),
        "influence": {"x_m": [float(v) for v in x[::4]], "deflection_m_per_n": [float(v) for v in w1[::4]]},
    })
    z = sc.track.rail.section_modulus
    if z is not None:
        out["max_rail_stress_pa"] = float(static_track.bending_stress(max(abs(m.max()), abs(m.min())), z.si))
    lim = sc.limits
    if lim.rail_deflection is not None:
        c = static_track.check_deflection(out["max_rail_deflection_m"], lim.rail_deflection.si)
        out["checks"].append({"id": "rail_deflection", "title": "Rail deflection under the train within the limit (§4)",
                              "value": out["max_rail_deflection_m"] * 1e3, "unit": "mm",
                              "limit": f"≤ {lim.rail_deflection.si * 1e3:.3g} mm ({lim.rail_deflection.given})",
                              "passed": bool(c.passed), "reason": c.reason})
    if lim.rail_bending_stress is not None and "max_rail_stress_pa" in out:
        c = static_track.check_bending_stress(out["max_rail_stress_pa"], lim.rail_bending_stress.si)
        out["checks"].append({"id": "rail_stress", "title": "Rail bending stress under the train within the allowable",
                              "value": out["max_rail_stress_pa"] / 1e6, "unit": "MPa",
                              "limit": f"≤ {lim.rail_bending_stress.si / 1e6:.4g} MPa ({lim.rail_bending_stress.given})",
                              "passed": bool(c.passed), "reason": c.reason})
    return out
