"""SDOF analysis (§1.3, §2.9, §4): derived quantities, spectra, Fig. 1.2 family, bands, checks."""

from __future__ import annotations

from typing import Any

import numpy as np

from reportgen.analysis.common import as_list, sdof_transmissibility, damping_on_grid, support_stiffness_per_area
from reportgen.models import bands, sdof
from reportgen.scenario import Scenario

#: §4 of the 1975 report: "the resonance frequency ... in the range 8 to 25 Hz".
RESONANCE_RANGE_HZ = (8.0, 25.0)

#: Frequencies (Hz) at which the design summary quotes the SDOF insertion loss.
SUMMARY_FREQUENCIES_HZ = (8.0, 16.0, 31.5, 63.0, 125.0, 250.0)


def compute_sdof(sc: Scenario, f: np.ndarray) -> dict[str, Any]:
    """SDOF model (§1.3, §2.9): derived quantities, spectra, family, checks."""
    m = sc.track.mass_per_area_si
    width = sc.track.width_si
    ks = support_stiffness_per_area(sc)
    f0 = float(sdof.resonance_frequency(ks, m))
    kind, damping = damping_on_grid(sc, f, f0)
    t = sdof_transmissibility(kind, f, f0, damping)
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
    tfine = sdof_transmissibility(kind, fine, f0, dfine)
    ipk = int(np.argmax(tfine))
    summary = []
    for fs in SUMMARY_FREQUENCIES_HZ + (f0,):
        _, ds = damping_on_grid(sc, np.array([fs]), f0)
        ts = float(sdof_transmissibility(kind, fs, f0, ds[0]))
        summary.append({"frequency_hz": float(fs), "transmissibility_db": float(sdof.transmissibility_db(ts)),
                        "insertion_loss_db": float(sdof.insertion_loss_db(ts)), "at_resonance": bool(fs == f0)})
    summary.sort(key=lambda r: r["frequency_hz"])
    ratio = np.geomspace(0.1, 10.0, 400)
    family = [{"damping_ratio": float(z), "transmissibility_db": as_list(sdof.transmissibility_db(sdof.transmissibility_viscous(ratio, 1.0, z)))}
              for z in sc.report.damping_family]
    _, dr = damping_on_grid(sc, ratio * f0, f0)
    design_curve = as_list(sdof.transmissibility_db(sdof_transmissibility(kind, ratio * f0, f0, dr)))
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
    if width is not None:
        derived["slab_width_m"] = width
        derived["slab_mass_per_length_kg_per_m"] = m * width
        derived["support_stiffness_per_length_n_per_m2"] = ks * width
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
    band_table = sdof_band_table(sc, f0, kind)
    return {
        "bands": band_table,
        "derived": derived,
        "spectra": {
            "sdof_damping": as_list(damping),
            "sdof_transmissibility_db": as_list(sdof.transmissibility_db(t)),
            "sdof_insertion_loss_db": as_list(sdof.insertion_loss_db(t)),
            "sdof_asymptote_db": as_list(sdof.transmissibility_db(asym)),
        },
        "sdof_asymptote_equation": asym_eq,
        "sdof_summary": summary,
        "sdof_family": {"frequency_ratio": as_list(ratio), "curves": family, "design_transmissibility_db": design_curve},
        "checks": checks,
    }




def bands_in_range(f_min: float, f_max: float, fraction: int = 3) -> bands.Bands:
    """IEC 61260-1 bands whose exact mid-band frequency lies in [f_min, f_max]."""
    b = bands.fractional_octave_bands(max(f_min, 0.1), f_max, fraction)
    keep = (b.center >= f_min * (1 - 1e-12)) & (b.center <= f_max * (1 + 1e-12))
    return bands.Bands(*(np.asarray(a)[keep] for a in b))


def sdof_band_table(sc: Scenario, f0: float, kind: str) -> dict[str, Any]:
    """SDOF insertion loss in one-third-octave and octave bands (energy average of |T_F|^2
    over each band of IEC 61260-1, the analytic T_F of eq. 2.47/2.49 with the design's damping)."""

    def t_of_f(freq):
        _, d = damping_on_grid(sc, np.asarray(freq, dtype=float), f0)
        return sdof_transmissibility(kind, freq, f0, d)

    out = {}
    for name, fraction in (("third_octave", 3), ("octave", 1)):
        b = bands_in_range(sc.frequency.min.si, sc.frequency.max.si, fraction)
        t2 = bands.band_energy_average_function(t_of_f, b.lower, b.upper)
        out[name] = {
            "nominal_hz": as_list(b.nominal), "center_hz": as_list(b.center),
            "lower_hz": as_list(b.lower), "upper_hz": as_list(b.upper),
            "sdof_insertion_loss_db": as_list(-10.0 * np.log10(t2)),
        }
    return out
