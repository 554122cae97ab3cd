"""Scenario -> results: runs the physics core and collects pure data (SI).

The returned dictionary is the ``results.json`` contract documented in
``docs/results.md``; templates and figures read it and compute no physics.
"""

from __future__ import annotations

import platform
from typing import Any

import numpy as np

import reportgen
from reportgen.models import sdof
from reportgen.scenario import Q, Scenario, sha256_text

RESULTS_SCHEMA_VERSION = 1

#: §4 of the 1975 report: "the resonance frequency ... in the range 8 to 25 Hz".
RESONANCE_RANGE_HZ = (8.0, 25.0)

#: Frequencies (Hz) at which the design summary quotes the SDOF insertion loss.
SUMMARY_FREQUENCIES_HZ = (8.0, 16.0, 31.5, 63.0, 125.0, 250.0)


def frequency_grid(sc: Scenario) -> np.ndarray:
    """The scenario's frequency grid [Hz]."""
    g = sc.frequency
    if g.spacing == "log":
        return np.geomspace(g.min.si, g.max.si, g.points)
    return np.linspace(g.min.si, g.max.si, g.points)


def _inputs(model, prefix: str = "") -> list[dict[str, Any]]:
    """Every quantity of the scenario as given and in SI, in document order."""
    rows = []
    for name in type(model).model_fields:
        value = getattr(model, name)
        path = f"{prefix}{name}"
        if isinstance(value, Q):
            rows.append({"field": path, "given": value.given, "si": value.si, "si_unit": value.si_unit})
        elif hasattr(type(value), "model_fields"):
            rows.extend(_inputs(value, path + "."))
        elif isinstance(value, list) and value and hasattr(type(value[0]), "model_fields"):
            for i, item in enumerate(value):
                rows.extend(_inputs(item, f"{path}[{i}]."))
        elif isinstance(value, float) and not isinstance(value, bool) and not path.startswith("report."):
            rows.append({"field": path, "given": repr(value), "si": value, "si_unit": "1"})
    return rows


def support_stiffness_per_area(sc: Scenario) -> float:
    """K_s [N/m^3] from whichever description the scenario gives (eq. 2.5b inverted)."""
    sup, slab = sc.track.support, sc.track.slab
    m = slab.mass_per_area_si
    if sup.stiffness_per_area is not None:
        return sup.stiffness_per_area.si
    if sup.stiffness_per_length is not None:
        return sup.stiffness_per_length.si / slab.width.si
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


def _sdof_t(kind: str, f, f0, damping):
    if kind == "solid":
        return sdof.transmissibility_solid(f, f0, damping)
    return sdof.transmissibility_viscous(f, f0, damping)


def _list(a) -> list[float]:
    return [float(x) for x in np.asarray(a, dtype=float).ravel()]


def compute_sdof(sc: Scenario, f: np.ndarray) -> dict[str, Any]:
    """SDOF model (§1.3, §2.9): derived quantities, spectra, family, checks."""
    slab = sc.track.slab
    m = slab.mass_per_area_si
    ks = support_stiffness_per_area(sc)
    f0 = float(sdof.resonance_frequency(ks, m))
    kind, damping = damping_on_grid(sc, f, f0)
    t = _sdof_t(kind, f, f0, damping)
    # damping at resonance, in both conventions (eq. 2.48)
    _, d0 = damping_on_grid(sc, np.array([f0]), f0)
    if kind == "solid":
        eta0, zeta0 = float(d0[0]), float(d0[0]) / 2.0
        asym = sdof.transmissibility_solid_asymptote(f, f0, damping)
        asym_eq = "2.50"
    else:
        zeta0, eta0 = float(d0[0]), 2.0 * float(d0[0])
        asym = sdof.transmissibility_viscous_asymptote(f, f0, damping)
        asym_eq = "2.51"
    # peak on a fine grid around resonance (the design's own damping model)
    fine = f0 * np.geomspace(0.5, 1.5, 4001)
    _, dfine = damping_on_grid(sc, fine, f0)
    tfine = _sdof_t(kind, fine, f0, dfine)
    ipk = int(np.argmax(tfine))
    summary = []
    for fs in SUMMARY_FREQUENCIES_HZ + (f0,):
        _, ds = damping_on_grid(sc, np.array([fs]), f0)
        ts = float(_sdof_t(kind, fs, f0, ds[0]))
        summary.append({"frequency_hz": float(fs), "transmissibility_db": float(sdof.transmissibility_db(ts)),
                        "insertion_loss_db": float(sdof.insertion_loss_db(ts)), "at_resonance": bool(fs == f0)})
    summary.sort(key=lambda r: r["frequency_hz"])
    ratio = np.geomspace(0.1, 10.0, 400)
    family = [{"damping_ratio": float(z), "transmissibility_db": _list(sdof.transmissibility_db(sdof.transmissibility_viscous(ratio, 1.0, z)))}
              for z in sc.report.damping_family]
    _, dr = damping_on_grid(sc, ratio * f0, f0)
    design_curve = _list(sdof.transmissibility_db(_sdof_t(kind, ratio * f0, f0, dr)))
    derived = {
        "slab_resonance_hz": f0,
        "slab_resonance_rad_per_s": 2.0 * np.pi * f0,
        "slab_mass_per_area_kg_per_m2": m,
        "support_stiffness_per_area_n_per_m3": ks,
        "support_damping_model": {"solid": "solid (eq. 2.47)", "viscous": "viscous (eq. 2.49)"}[kind]
        + (" from a frequency table (§4)" if sc.track.support.damping.table is not None else ""),
        "support_loss_factor_at_resonance": eta0,
        "support_damping_ratio_at_resonance": zeta0,
        "static_deflection_self_weight_m": float(sdof.static_deflection(f0)),
        "sdof_peak_transmissibility_db": float(sdof.transmissibility_db(tfine[ipk])),
        "sdof_peak_frequency_hz": float(fine[ipk]),
        "sdof_unity_crossing_hz": float(f0 * np.sqrt(2.0)),
    }
    if slab.width is not None:
        derived["slab_width_m"] = slab.width.si
        derived["slab_mass_per_length_kg_per_m"] = m * slab.width.si
        derived["support_stiffness_per_length_n_per_m2"] = ks * slab.width.si
    lo, hi = RESONANCE_RANGE_HZ
    ok = lo <= f0 <= hi
    checks = [{
        "id": "resonance_range",
        "title": "Slab resonance within 8-25 Hz (§4)",
        "value": f0, "unit": "Hz", "limit": f"{lo:g}-{hi:g} Hz", "passed": bool(ok),
        "reason": (f"{f0:.2f} Hz lies within {lo:g}-{hi:g} Hz" if ok else
                   f"{f0:.2f} Hz is {'below' if f0 < lo else 'above'} the recommended {lo:g}-{hi:g} Hz: "
                   + ("risk of amplifying the static-load passage vibration (§4)" if f0 < lo
                      else "risk of amplification in the 31.5 Hz octave band (§4)")),
    }]
    return {
        "derived": derived,
        "spectra": {
            "sdof_damping": _list(damping),
            "sdof_transmissibility_db": _list(sdof.transmissibility_db(t)),
            "sdof_insertion_loss_db": _list(sdof.insertion_loss_db(t)),
            "sdof_asymptote_db": _list(sdof.transmissibility_db(asym)),
        },
        "sdof_asymptote_equation": asym_eq,
        "sdof_summary": summary,
        "sdof_family": {"frequency_ratio": _list(ratio), "curves": family, "design_transmissibility_db": design_curve},
        "checks": checks,
    }


def software_versions() -> dict[str, str]:
    """Versions of everything that can change a number or a byte of the report."""
    from importlib.metadata import version

    out = {"reportgen": reportgen.__version__, "python": platform.python_version()}
    for dist in ("numpy", "scipy", "matplotlib", "weasyprint", "pydyf", "fonttools", "jinja2", "pint", "pydantic", "pyyaml"):
        try:
            out[dist] = version(dist)
        except Exception:  # pragma: no cover - a missing optional dist
            out[dist] = "not installed"
    return out


def compute(sc: Scenario, scenario_text: str) -> dict[str, Any]:
    """Run every model the scenario describes and return the results contract."""
    f = frequency_grid(sc)
    s = compute_sdof(sc, f)
    models = ["sdof"]
    results: dict[str, Any] = {
        "schema_version": RESULTS_SCHEMA_VERSION,
        "scenario": {"name": sc.name, "title": sc.title, "sha256": sha256_text(scenario_text)},
        "software": {"version": reportgen.__version__, "versions": software_versions()},
        "models": models,
        "inputs": _inputs(sc.track, "track.") + _inputs(sc.frequency, "frequency."),
        "derived": dict(s["derived"]),
        "spectra": {"frequency_hz": _list(f), **s["spectra"]},
        "sdof": {"asymptote_equation": s["sdof_asymptote_equation"], "summary": s["sdof_summary"], "family": s["sdof_family"]},
        "checks": list(s["checks"]),
    }
    return results
