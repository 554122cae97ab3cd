"""Comparison -> results: compute every design, tabulate, rank, difference and conclude.

Everything the comparison report shows is computed here; templates and figures
only read the returned dictionary (the comparison ``results.json``, documented
in ``docs/results.md`` under "Comparison results").

Insertion loss between two designs A (the reference) and B is the difference of
the same band level of the two designs:

* exact model: IL_AB = 10 log10(Pi_F,A / Pi_F,B) = L_Pi,A - L_Pi,B, with
  Pi_F/S_q the integrated floor-force spectrum averaged over the band;
* SDOF model:  IL_AB = 20 log10(T_F,A / T_F,B), with T_F^2 (eq. 2.47/2.49)
  energy-averaged over the band.

Positive IL_AB: B transmits less force than A.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from reportgen.analysis.common import damping_on_grid, sdof_transmissibility, support_stiffness_per_area
from reportgen.analysis.slab import WEIGHTED_RANGE_HZ
from reportgen.models import bands
from reportgen.models import sdof as sdof_model
from reportgen.compute import RESULTS_SCHEMA_VERSION, compute as design_compute, software_versions
from reportgen.report.formatting import db as fmt_db
from reportgen.scenario import sha256_text

import reportgen

#: octave bands of the summary and insertion-loss tables (nominal Hz)
BANDS = [16.0, 31.5, 63.0, 125.0]
#: modes whose contributions are overlaid (index in results["slab"]["per_mode_db"])
OVERLAY_MODES = {0: "translation", 1: "rocking"}
#: band-weighted SDOF levels closer than this are "the same" in the conclusion [dB]
SAME_DB = 0.05


def _band_value(table: Optional[dict], key: str, nominal: float) -> Optional[float]:
    if not table or nominal not in table.get("nominal_hz", []):
        return None
    v = table[key][table["nominal_hz"].index(nominal)]
    return None if v is None else float(v)


def _sub(a, b):
    return None if a is None or b is None else float(a) - float(b)


def _neg(a):
    return None if a is None else -float(a)


def _sdof_weighted_db(sc) -> Optional[float]:
    """10 log10 of the band energy average of T_F^2 over 10-175 Hz, integrated analytically
    (the design's own damping model, eq. 2.47/2.49), as the SDOF octave bands are: a single
    number that does not depend on the frequency grid."""
    lo, hi = WEIGHTED_RANGE_HZ
    f0 = float(sdof_model.resonance_frequency(support_stiffness_per_area(sc), sc.track.mass_per_area_si))
    kind, _ = damping_on_grid(sc, np.array([lo]), f0)

    def t_of_f(freq):
        _, d = damping_on_grid(sc, np.asarray(freq, dtype=float), f0)
        return sdof_transmissibility(kind, freq, f0, d)

    t2 = bands.band_energy_average_function(t_of_f, np.array([lo]), np.array([hi]), points_per_band=65537)
    return float(10.0 * np.log10(t2[0]))


def _design_entry(d, sc, r: dict, overridden: bool) -> dict[str, Any]:
    der = r["derived"]
    has_exact = "integrated_force_exact_db" in r["spectra"]
    sdof_oct = r.get("bands", {}).get("octave")
    slab_oct = r.get("slab", {}).get("octave_bands")
    slab = r.get("slab", {})
    coinc_modelled = "coincidence_in_range_hz" in slab
    summary = {
        "resonance_hz": der["slab_resonance_hz"],
        "sdof_peak_transmissibility_db": der["sdof_peak_transmissibility_db"],
        "sdof_peak_frequency_hz": der["sdof_peak_frequency_hz"],
        "bands_nominal_hz": list(BANDS),
        "sdof_transmissibility_octave_db": [_neg(_band_value(sdof_oct, "sdof_insertion_loss_db", b)) for b in BANDS],
        "integrated_force_exact_octave_db": [_band_value(slab_oct, "exact_db", b) for b in BANDS] if has_exact else None,
        "sdof_transmissibility_10_175_db": _sdof_weighted_db(sc),
        "integrated_force_10_175_db": der.get("integrated_force_10_175_hz_db"),
        "insertion_loss_exact_10_175_db": der.get("insertion_loss_10_175_hz_db"),
        "max_rail_deflection_m": der.get("max_rail_deflection_m"),
        "max_rail_stress_pa": der.get("max_rail_stress_pa"),
        "mass_per_length_kg_per_m": der.get("slab_mass_per_length_kg_per_m"),
        "coincidence_modelled": coinc_modelled,
        "coincidence_in_range_hz": list(slab.get("coincidence_in_range_hz", [])),
        "checks_passed": r["metrics"]["checks_passed"],
        "checks_total": r["metrics"]["checks_total"],
    }
    per_mode = [{"mode": m["mode"], "index": m["index"], "role": OVERLAY_MODES[m["index"]], "db": m["db"]}
                for m in slab.get("per_mode_db", []) if m["index"] in OVERLAY_MODES]
    return {
        "name": d.scenario.name,
        "label": d.label,
        "title": d.scenario.title,
        "file": d.file,
        "sha256": sha256_text(d.text),
        "models": list(r["models"]),
        "has_exact_model": has_exact,
        "frequency_overridden": overridden,
        "metrics": r["metrics"],
        "summary": summary,
        "checks": [{k: c[k] for k in ("id", "title", "value", "unit", "limit", "passed", "reason")} for c in r["checks"]],
        "spectra": {
            "frequency_hz": r["spectra"]["frequency_hz"],
            "sdof_transmissibility_db": r["spectra"]["sdof_transmissibility_db"],
            "integrated_force_exact_db": r["spectra"].get("integrated_force_exact_db"),
            "per_mode_db": per_mode,
        },
        "_octaves": {"sdof_il": [_band_value(sdof_oct, "sdof_insertion_loss_db", b) for b in BANDS],
                     "exact_il": [_band_value(slab_oct, "insertion_loss_db", b) for b in BANDS] if has_exact else None},
    }


def _ranking(designs: list[dict]) -> list[dict]:
    exact = [d for d in designs if d["has_exact_model"] and d["summary"]["integrated_force_10_175_db"] is not None]
    rest = [d for d in designs if d not in exact and d["summary"]["sdof_transmissibility_10_175_db"] is not None]
    out = []
    for basis, group, key, metric in (
        ("exact", exact, "integrated_force_10_175_db", "pi_f_10_175_db"),
        ("sdof", rest, "sdof_transmissibility_10_175_db", "sdof_transmissibility_10_175_db"),
    ):
        group = sorted(group, key=lambda d: (d["summary"][key], d["name"]))
        for i, d in enumerate(group):
            v = d["summary"][key]
            out.append({"rank": len(out) + 1, "rank_in_basis": i + 1, "name": d["name"], "label": d["label"], "basis": basis,
                        "metric": metric, "value_db": v, "above_best_db": v - group[0]["summary"][key]})
    return out


def _il_row(name, label, sdof, exact, sdof_w, exact_w) -> dict:
    return {"name": name, "label": label, "sdof_db": sdof, "exact_db": exact,
            "sdof_minus_exact_db": [_sub(a, b) for a, b in zip(sdof, exact)] if exact is not None else None,
            "sdof_10_175_db": sdof_w, "exact_10_175_db": exact_w, "sdof_minus_exact_10_175_db": _sub(sdof_w, exact_w)}


def _insertion_loss(designs: list[dict], ref_name: str) -> dict[str, Any]:
    ref = next(d for d in designs if d["name"] == ref_name)
    rs = ref["summary"]
    re_rigid = []
    for d in designs:
        s, o = d["summary"], d["_octaves"]
        re_rigid.append(_il_row(d["name"], d["label"], o["sdof_il"], o["exact_il"],
                                _neg(s["sdof_transmissibility_10_175_db"]), s["insertion_loss_exact_10_175_db"]))
    re_ref = []
    for d in designs:
        if d is ref:
            continue
        s = d["summary"]
        sdof = [_sub(a, b) for a, b in zip(rs["sdof_transmissibility_octave_db"], s["sdof_transmissibility_octave_db"])]
        exact = None
        if rs["integrated_force_exact_octave_db"] is not None and s["integrated_force_exact_octave_db"] is not None:
            exact = [_sub(a, b) for a, b in zip(rs["integrated_force_exact_octave_db"], s["integrated_force_exact_octave_db"])]
        re_ref.append(_il_row(d["name"], d["label"], sdof, exact,
                              _sub(rs["sdof_transmissibility_10_175_db"], s["sdof_transmissibility_10_175_db"]),
                              _sub(rs["integrated_force_10_175_db"], s["integrated_force_10_175_db"])))
    # spectral differences, when every design is on the same grid
    f_ref = ref["spectra"]["frequency_hz"]
    spectra = None
    if all(d["spectra"]["frequency_hz"] == f_ref for d in designs):
        rows = []
        for d in designs:
            if d is ref:
                continue
            sd = [a - b for a, b in zip(ref["spectra"]["sdof_transmissibility_db"], d["spectra"]["sdof_transmissibility_db"])]
            ex = None
            if ref["spectra"]["integrated_force_exact_db"] is not None and d["spectra"]["integrated_force_exact_db"] is not None:
                ex = [a - b for a, b in zip(ref["spectra"]["integrated_force_exact_db"], d["spectra"]["integrated_force_exact_db"])]
            rows.append({"name": d["name"], "label": d["label"], "sdof_db": sd, "exact_db": ex})
        spectra = {"frequency_hz": f_ref, "re_reference": rows}
    return {
        "reference": ref_name,
        "reference_label": ref["label"],
        "definition": {
            "exact": "IL_AB = 10 log10(Pi_F,A / Pi_F,B): difference of the band-averaged integrated floor-force spectra "
                     "10 log10(Pi_F/S_q) of designs A and B (exact model)",
            "sdof": "IL_AB = 20 log10(T_F,A / T_F,B): difference of the band levels 10 log10 mean(T_F^2) of the SDOF model "
                    "(eq. 2.47/2.49) of designs A and B",
            "re_rigid": "A = the same rail and fasteners on a rigid floor (exact model) or T_F = 1 (SDOF)",
            "sign": "positive: B transmits less force than A; sdof_minus_exact > 0: the SDOF model overestimates the benefit",
        },
        "bands_nominal_hz": list(BANDS),
        "weighted_range_hz": list(WEIGHTED_RANGE_HZ),
        "re_rigid": re_rigid,
        "re_reference": re_ref,
        "spectra": spectra,
    }


def _fmt_band(b: float) -> str:
    return f"{b:g} Hz"


def _join(items: list[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _conclusion(designs: list[dict], ranking: list[dict], il: dict) -> list[str]:
    by_name = {d["name"]: d for d in designs}
    out: list[str] = []
    lo, hi = WEIGHTED_RANGE_HZ
    exact = [r for r in ranking if r["basis"] == "exact"]
    sdof_only = [r for r in ranking if r["basis"] == "sdof"]
    if exact:
        best = exact[0]
        others = [f"{r['label']} (+{fmt_db(r['above_best_db'])} dB)" for r in exact[1:]]
        s = (f"By the band-weighted exact integrated floor-force spectrum Π_F/S_q over {lo:g}–{hi:g} Hz (§2.11), "
             f"{best['label']} transmits least force to the tunnel floor ({fmt_db(best['value_db'])} dB re 1 m⁻²)")
        s += (f"; then {_join(others)}." if others else ".")
        out.append(s)
    else:
        out.append(f"No design has a rail, so none has the exact model; all are ranked by the SDOF model only.")
    if sdof_only and exact:
        names = _join([r["label"] for r in sdof_only])
        vals = _join([f"{fmt_db(r['value_db'])} dB" for r in sdof_only])
        out.append(f"{names} {'has' if len(sdof_only) == 1 else 'have'} no exact model (no rail is given) and "
                   f"{'is' if len(sdof_only) == 1 else 'are'} ranked by the SDOF model only "
                   f"(band-weighted 10 log10 T_F² over {lo:g}–{hi:g} Hz: {vals}), which cannot be compared with Π_F.")
    sd = [(d["summary"]["sdof_transmissibility_10_175_db"], d) for d in designs if d["summary"]["sdof_transmissibility_10_175_db"] is not None]
    if len(sd) >= 2:
        vals = [v for v, _ in sd]
        if max(vals) - min(vals) < SAME_DB:
            which = "both designs" if len(sd) == 2 else f"all {len(sd)} designs"
            tail = "; only the exact model separates them." if exact else "."
            out.append(f"The SDOF model gives the same band-weighted transmissibility ({fmt_db(vals[0])} dB) for "
                       f"{which}, so it cannot tell them apart{tail}")
        else:
            order = sorted(sd, key=lambda t: (t[0], t[1]["name"]))
            out.append("By the SDOF model alone the order is " + _join([f"{d['label']} ({fmt_db(v)} dB)" for v, d in order]) + ".")
    over = []
    for row in il["re_rigid"]:
        diffs = row["sdof_minus_exact_db"]
        if not diffs:
            continue
        pairs = [(v, b) for v, b in zip(diffs, il["bands_nominal_hz"]) if v is not None]
        if not pairs:
            continue
        v, b = max(pairs)
        word = "overestimates" if v > 0 else "underestimates"
        over.append(f"{row['label']} by up to {fmt_db(abs(v))} dB ({_fmt_band(b)} octave)" if v > 0 else
                    f"{row['label']} ({word} in every band, least by {fmt_db(abs(v))} dB at {_fmt_band(b)})")
    if over:
        out.append("Against rigid mounting, the SDOF model overestimates the insertion loss of " + _join(over)
                   + " compared with the exact model (§2.9: the simple model can overestimate the performance by over 10 dB).")
    passing, failing = [], []
    for d in designs:
        failed = [c for c in d["checks"] if not c["passed"]]
        if failed:
            failing.append(f"{d['label']} fails {len(failed)} of {len(d['checks'])} checks: "
                           + "; ".join(f"{c['title']} ({c['reason']})" for c in failed) + ".")
        else:
            n = len(d["checks"])
            passing.append(f"{d['label']} ({n} check{'s' if n != 1 else ''})")
    if len(passing) == 1:
        out.append(f"{passing[0].replace(' (', ' passes every design check that applies to it (', 1)}.")
    elif passing:
        out.append(f"{_join(passing)} pass every design check that applies to them.")
    out.extend(failing)
    if exact:
        best = by_name[exact[0]["name"]]
        if any(not c["passed"] for c in best["checks"]):
            ok = [r for r in exact if all(c["passed"] for c in by_name[r["name"]]["checks"])]
            if ok:
                out.append(f"The lowest-force design, {best['label']}, fails a check; the lowest-force design that passes "
                           f"all its checks is {ok[0]['label']} (+{fmt_db(ok[0]['above_best_db'])} dB).")
            else:
                out.append("Every design with the exact model fails at least one check.")
    return out


def compute(cmp, scenario_text: str) -> dict[str, Any]:
    """Compute every design of the comparison (with the shared frequency grid, if given)."""
    designs = []
    for d in cmp.loaded:
        sc = d.scenario
        overridden = cmp.frequency is not None
        if overridden:
            sc = sc.model_copy(update={"frequency": cmp.frequency})
        designs.append(_design_entry(d, sc, design_compute(sc, d.text), overridden))
    ranking = _ranking(designs)
    il = _insertion_loss(designs, cmp.reference_name)
    conclusion = _conclusion(designs, ranking, il)
    for d in designs:
        d.pop("_octaves")
    return {
        "schema_version": RESULTS_SCHEMA_VERSION,
        "kind": "comparison",
        "scenario": {"name": cmp.name, "title": cmp.title, "sha256": sha256_text(scenario_text)},
        "software": {"version": reportgen.__version__, "versions": software_versions()},
        "frequency": (None if cmp.frequency is None else
                      {"min_hz": cmp.frequency.min.si, "max_hz": cmp.frequency.max.si,
                       "points": cmp.frequency.points, "spacing": cmp.frequency.spacing}),
        "reference": cmp.reference_name,
        "designs": designs,
        "ranking": ranking,
        "insertion_loss": il,
        "conclusion": conclusion,
    }
