"""Floating-tie analysis (§2.10): the exact wavenumber-domain model with the ties smeared
into an orthotropic plate (no along-track bending or twisting: cross-modes independent of
k_x, straight dispersion lines), and the 1975 results eq. 2.56-2.59 as published."""

from __future__ import annotations

from typing import Any

import numpy as np

from reportgen.analysis.common import as_list
from reportgen.analysis.params import rail_parameters, tie_parameters
from reportgen.analysis.slab import (
    SHOWN_MODES, N_ELEMENTS, WEIGHTED_RANGE_HZ, band_weighted, db10, mode_contributions, octave_table,
)
from reportgen.models import rail as rail_model, slab_1975, slab_exact, strip_modes, ties_1975
from reportgen.models.sdof import transmissibility_solid
from reportgen.scenario import Scenario


def tie_modes(ties) -> tuple[slab_exact.KxIndependentModes, np.ndarray, np.ndarray]:
    """Cross-modes of the smeared ties: the free-free strip at k_x = 0 (eq. B.3/B.4 with
    k_x = 0), modal bending B_n = D_y gamma_n^4 independent of k_x (§2.10)."""
    sm = strip_modes.StripModes(ties, n_elements=N_ELEMENTS)
    m0 = sm.solve(0.0)
    g4 = np.maximum(m0.gamma4[0], 0.0)
    psi = m0.psi_y0[0]
    return slab_exact.KxIndependentModes(ties.width, ties.bending_stiffness * g4, psi), g4, psi


def compute_ties(sc: Scenario, f: np.ndarray) -> dict[str, Any]:
    """Everything the floating-tie report shows."""
    rail, ties = rail_parameters(sc), tie_parameters(sc)
    omega = 2 * np.pi * f
    modes, g4, psi = tie_modes(ties)
    res = slab_exact.integrated_force_spectrum(rail, ties, f, modes=modes)
    total, per_mode = res.total, res.per_mode
    rigid = rail_model.rigid_base_integrated_force_spectrum(rail, ties.width, f)
    receptance = slab_exact.rail_receptance(rail, ties, f, modes=modes)
    omega_os = np.sqrt(ties.support_stiffness / ties.mass_per_area)
    cross_hz = np.sqrt((ties.bending_stiffness * g4 + ties.support_stiffness) / ties.mass_per_area) / (2 * np.pi)

    # 1975, as published (printed normalisation is L^2 x the consistent Pi_F/S_q, see docs/errata.md)
    L = ties.width
    cm = ties_1975.tie_cross_modes(ties, n_elastic=3, include_rocking=False)
    e258 = ties_1975.eq_2_58_integrated_spectrum(omega, rail, ties, cm["gamma"], cm["psi_y0"], form="published") / L**2
    e258c = ties_1975.eq_2_58_integrated_spectrum(omega, rail, ties, cm["gamma"], cm["psi_y0"], form="corrected") / L**2
    cm_all = ties_1975.tie_cross_modes(ties, n_elastic=3, include_rocking=True)
    e257_rock = ties_1975.eq_2_57_integrated_spectrum(omega, rail, ties, cm_all["gamma"], cm_all["psi_y0"]) / L**2
    k1 = rail_model.kappa1(rail)
    e259 = ties_1975.eq_2_59_integrated_spectrum(omega, omega_os, ties.support_loss_factor, L, k1) / L**2
    second = float(ties_1975.eq_2_59_second_factor(L, k1))
    second_correct = float(ties_1975.eq_2_59_second_factor(L, k1, "delta0"))
    t_sdof = transmissibility_solid(f, omega_os / (2 * np.pi), ties.support_loss_factor)

    lo, hi = WEIGHTED_RANGE_HZ
    weighted = {}
    if f[0] <= lo and f[-1] >= hi:
        weighted = {"exact_db": 10 * np.log10(band_weighted(f, total, lo, hi)),
                    "rigid_db": 10 * np.log10(band_weighted(f, rigid, lo, hi))}
        weighted["insertion_loss_db"] = weighted["rigid_db"] - weighted["exact_db"]
    octs = octave_table(f, {"exact": total, "rigid": rigid, "e258": e258, "e258c": e258c}, float(f[0]), float(f[-1]), 1)
    for key, name in (("e258", "eq_2_58_db"), ("e258c", "eq_2_58_corrected_db")):
        octs[name] = as_list(db10(octs.pop(key)))
    octs["exact_db"] = as_list(db10(octs.pop("exact")))
    octs["insertion_loss_db"] = as_list(db10(octs.pop("rigid")) - np.array(octs["exact_db"]))
    n_show = min(SHOWN_MODES, per_mode.shape[0])
    t = sc.track.ties
    derived = {
        "rail_resonance_hz": float(rail_model.natural_frequency(rail)) / (2 * np.pi),
        "kappa1_per_m4": float(k1),
        "beta": rail.mass_per_length / (ties.mass_per_area * L),
        "tie_mass_kg": t.mass_si,
        "tie_mass_per_area_kg_per_m2": ties.mass_per_area,
        "tie_mass_per_length_kg_per_m": ties.mass_per_area * L,
        "tie_cross_bending_stiffness_n_m": ties.bending_stiffness,
        "tie_support_stiffness_per_area_n_per_m3": ties.support_stiffness,
        "tie_cross_mode_resonances_hz": as_list(np.sort(cross_hz)),
        "tie_cross_mode_resonances_1975_hz": as_list(cm_all["frequency"]),
        "eq_2_59_second_factor": second,
        "eq_2_59_second_factor_correct": second_correct,
        "coincidence_hz": [],
        "integrated_force_10_175_hz_db": weighted.get("exact_db"),
        "insertion_loss_10_175_hz_db": weighted.get("insertion_loss_db"),
        "psi_y0_at_kx0": as_list(psi[:n_show]),
    }
    spectra = {
        "integrated_force_exact_db": as_list(db10(total)),
        "integrated_force_rigid_mount_db": as_list(db10(rigid)),
        "insertion_loss_exact_db": as_list(db10(rigid) - db10(total)),
        "integrated_force_eq_2_58_db": as_list(db10(e258)),
        "integrated_force_eq_2_58_corrected_db": as_list(db10(e258c)),
        "integrated_force_eq_2_57_with_rocking_db": as_list(db10(e257_rock)),
        "integrated_force_eq_2_59_db": as_list(db10(e259)),
        "rail_receptance_m_per_n": as_list(np.abs(receptance)),
        "rail_receptance_rigid_base_m_per_n": as_list(np.abs(rail_model.point_receptance(rail, omega))),
        "sdof_transmissibility_slab_loss_db": as_list(20 * np.log10(t_sdof)),
        "transmissibility_eq_2_53_db": as_list(20 * np.log10(slab_1975.first_mode_zero_wavenumber_transmissibility(omega, rail, ties))),
    }
    ok = abs(second - 2.0) <= 0.5
    exc = None
    if sc.excitation is not None:
        from reportgen.analysis.excitation import compute_excitation

        exc = compute_excitation(sc, f, 1.0 / (-1j * omega * receptance), total, per_mode[0], t_sdof)
    return {
        "excitation": exc,
        "derived": derived,
        "spectra": spectra,
        "slab": {
            **mode_contributions(f, per_mode, total),
            "octave_bands": octs,
            "weighted_10_175": weighted,
        },
        "ties": {
            "smeared": {"rho_s_kg_per_m2": ties.mass_per_area, "d_y_n_m": ties.bending_stiffness,
                        "k_s_n_per_m3": ties.support_stiffness, "width_m": L, "spacing_m": t.spacing.si,
                        "tie_width_m": t.width.si},
            "claim_second_factor": {"value": second, "correct_value": second_correct, "holds": bool(ok),
                                    "text": (f"L(κ₁/64)^¼ = {second:.2f} for this design (the correct factor of the squared "
                                             f"integrand gives {second_correct:.2f}); §2.10 says “approximately two for typical "
                                             "floating-tie systems”: " + ("consistent" if ok else "not so here"))},
        },
        "checks": [],
    }
