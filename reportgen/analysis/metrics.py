"""Design metrics: the few numbers that rank designs, taken from a results dictionary.

The same numbers the reports print (they are read from the results of
:func:`reportgen.compute.compute`), so a sweep, a comparison and a design report
can never disagree. ``METRICS`` documents each one.
"""

from __future__ import annotations

from typing import Any

#: name -> (unit, description, "lower" or "higher" is better)
METRICS: dict[str, tuple[str, str, str]] = {
    "resonance_hz": ("Hz", "rigid-body resonance of the slab or ties on the supports (eq. 2.5b)", "lower"),
    "pi_f_10_175_db": ("dB re 1 m^-2", "exact integrated floor-force spectrum Pi_F/S_q, band average 10-175 Hz (§2.11)", "lower"),
    "il_exact_10_175_db": ("dB", "exact-model insertion loss re rigid mounting, 10-175 Hz", "higher"),
    "sdof_il_16_db": ("dB", "SDOF insertion loss, 16 Hz octave", "higher"),
    "sdof_il_31_5_db": ("dB", "SDOF insertion loss, 31.5 Hz octave", "higher"),
    "sdof_il_63_db": ("dB", "SDOF insertion loss, 63 Hz octave", "higher"),
    "sdof_il_125_db": ("dB", "SDOF insertion loss, 125 Hz octave", "higher"),
    "exact_il_16_db": ("dB", "exact-model insertion loss, 16 Hz octave", "higher"),
    "exact_il_31_5_db": ("dB", "exact-model insertion loss, 31.5 Hz octave", "higher"),
    "exact_il_63_db": ("dB", "exact-model insertion loss, 63 Hz octave", "higher"),
    "exact_il_125_db": ("dB", "exact-model insertion loss, 125 Hz octave", "higher"),
    "rail_deflection_m": ("m", "maximum static rail deflection under the train", "lower"),
    "checks_passed": ("-", "number of design checks passed", "higher"),
    "checks_total": ("-", "number of design checks", "-"),
    "all_checks_passed": ("-", "every design check passed (1) or not (0)", "higher"),
}

OCTAVES = {"16": 16.0, "31_5": 31.5, "63": 63.0, "125": 125.0}


def _band(table: dict | None, key: str, nominal: float):
    if not table or nominal not in table.get("nominal_hz", []):
        return None
    return float(table[key][table["nominal_hz"].index(nominal)])


def design_metrics(results: dict[str, Any]) -> dict[str, Any]:
    """The metrics of one computed design (None where the scenario does not provide it)."""
    d = results["derived"]
    out: dict[str, Any] = {
        "resonance_hz": d.get("slab_resonance_hz"),
        "pi_f_10_175_db": d.get("integrated_force_10_175_hz_db"),
        "il_exact_10_175_db": d.get("insertion_loss_10_175_hz_db"),
        "rail_deflection_m": d.get("max_rail_deflection_m"),
    }
    sdof_oct = results.get("bands", {}).get("octave")
    slab_oct = results.get("slab", {}).get("octave_bands")
    for tag, nominal in OCTAVES.items():
        out[f"sdof_il_{tag}_db"] = _band(sdof_oct, "sdof_insertion_loss_db", nominal)
        out[f"exact_il_{tag}_db"] = _band(slab_oct, "insertion_loss_db", nominal)
    checks = results.get("checks", [])
    out["checks_passed"] = sum(1 for c in checks if c["passed"])
    out["checks_total"] = len(checks)
    out["all_checks_passed"] = int(all(c["passed"] for c in checks))
    out["failed_checks"] = [c["id"] for c in checks if not c["passed"]]
    return out
