"""Tests of the 1975 floating-tie model (§2.10, eqs. 2.56-2.59).

Independent values:
* free-free beam roots of cos(x)cosh(x) = 1: 4.73004074, 7.85320462,
  10.9956078, 14.1371655, 17.2787597 (Blevins 1979, Table 8-1);
* int_{-inf}^{inf} du/(1+u^4) = pi/sqrt(2), int du/(1+u^4)^2 = 3 pi/(4 sqrt 2)
  (Gradshteyn & Ryzhik 3.241.4), checked here also with scipy.quad;
* Appendix A: L = 10 ft, kappa1 = 0.041 ft^-4.
"""

import math

import numpy as np
import pytest
from scipy import integrate

from reportgen.models import rail as rl
from reportgen.models import ties_1975 as t
from reportgen.models.parameters import RailParameters, SlabParameters

FT = 0.3048

BLEVINS = [4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597]


def test_free_free_roots():
    # table printed to 9 significant figures: half a unit of the last digit
    np.testing.assert_allclose(t.free_free_beam_roots(5), BLEVINS, rtol=0, atol=5e-8)


def test_mode_shapes_orthonormal_norm_L():
    width = 2.6
    y = np.linspace(0.0, width, 40001)
    psi = t.cross_mode_shapes(y, width, 6)
    gram = integrate.simpson(psi[:, None, :] * psi[None, :, :], x=y, axis=-1) / width
    np.testing.assert_allclose(gram, np.eye(8), atol=1e-8)
    # Blevins normalisation of the elastic modes: |psi| = 2 at both free ends
    np.testing.assert_allclose(np.abs(psi[2:, [0, -1]]), 2.0, rtol=1e-9)


def test_mode_shape_naive_formula():
    gl = BLEVINS[0]
    s = (math.cosh(gl) - math.cos(gl)) / (math.sinh(gl) - math.sin(gl))
    y = 0.3
    naive = math.cos(gl * y) + math.cosh(gl * y) - s * (math.sin(gl * y) + math.sinh(gl * y))
    assert t.cross_mode_shapes(y, 1.0, 1)[2] == pytest.approx(naive, rel=1e-7)


def test_smeared_parameters():
    # tie 8.5 ft x 1 ft, 30 in spacing, 800 lb; EI 1e7 N m^2; pad 2e7 N/m per tie
    ell, b, a = 8.5 * FT, 1 * FT, 2.5 * FT
    m = 800 * 0.45359237
    p = t.smeared_tie_parameters(ell, b, a, m, 1.0e7, 2.0e7, 0.15, 2.646 * FT)
    assert isinstance(p, SlabParameters)
    assert p.mass_per_area == pytest.approx(m / (ell * a))
    assert p.bending_stiffness == pytest.approx(1.0e7 / a)
    assert p.support_stiffness == pytest.approx(2.0e7 / (ell * a))
    assert p.width == ell and p.support_loss_factor == 0.15
    with pytest.raises(ValueError):
        t.smeared_tie_parameters(ell, 1.1 * a, a, m, 1e7, 2e7, 0.15, 1.0)
    assert t.tie_mass(2400.0, 0.2, 2.6, 0.3) == pytest.approx(374.4)


def test_cross_mode_frequencies():
    ties = SlabParameters(400.0, 2.0e6, 2.6, 0.0, 4.0e6 * 2.5, 0.1, 0.75)
    modes = t.tie_cross_modes(ties, 2)
    omega_os = math.sqrt(ties.support_stiffness / ties.mass_per_area)
    # translation and rocking both at omega_os (gamma = 0)
    assert modes["omega"][0] == pytest.approx(omega_os)
    assert modes["omega"][1] == pytest.approx(omega_os)
    g1 = BLEVINS[0] / ties.width
    assert modes["omega"][2] == pytest.approx(
        math.sqrt((ties.bending_stiffness * g1**4 + ties.support_stiffness) / ties.mass_per_area), rel=1e-8
    )
    assert modes["psi_y0"][0] == 1.0
    assert modes["psi_y0"][1] == pytest.approx(math.sqrt(3) * (2 * 0.75 / 2.6 - 1))
    no_rock = t.tie_cross_modes(ties, 2, include_rocking=False)
    assert no_rock["omega"].size == 3


@pytest.mark.parametrize("delta", [0.0, 0.05, 0.2, 0.5, 1.0, 3.0])
def test_rail_integral_closed_form(delta):
    kappa1 = 4.75
    num = integrate.quad(lambda k: 1.0 / ((1 + k**4 / kappa1) ** 2 + delta**2), -np.inf, np.inf, epsabs=0, epsrel=1e-12)[0] / (2 * math.pi)
    assert rl.rail_wavenumber_integral(kappa1, delta) == pytest.approx(num, rel=1e-10)


def test_rail_integral_factor_vs_published():
    kappa1 = 0.041 / FT**4
    k4 = kappa1**0.25
    # (1/2pi) * 3 pi/(4 sqrt2) * kappa1^(1/4) = 3 kappa1^(1/4)/(8 sqrt 2)
    assert rl.rail_wavenumber_integral(kappa1, form="delta0") == pytest.approx(
        3 * math.pi / (4 * math.sqrt(2)) / (2 * math.pi) * k4, rel=1e-14
    )
    # printed (kappa1/64)^(1/4) = (1/2pi) int dk/(1 + k^4/kappa1) (first power)
    first_power = integrate.quad(lambda k: 1 / (1 + k**4 / kappa1), -np.inf, np.inf)[0] / (2 * math.pi)
    assert rl.rail_wavenumber_integral(kappa1, form="published") == pytest.approx(first_power, rel=1e-9)
    ratio = rl.rail_wavenumber_integral(kappa1, form="published") / rl.rail_wavenumber_integral(kappa1, form="delta0")
    assert ratio == pytest.approx(4.0 / 3.0, rel=1e-14)


def test_second_factor_appendix_a(case1):
    rail, slab = case1
    # feet: 10 * (0.041/64)^(1/4) = 1.5909; dimensionless, so identical in SI
    assert t.eq_2_59_second_factor(10.0, 0.041) == pytest.approx(10 * (0.041 / 64) ** 0.25)
    si = t.eq_2_59_second_factor(slab.width, rl.kappa1(rail))
    assert si == pytest.approx(1.5909, abs=1e-4)
    assert si == pytest.approx(t.eq_2_59_second_factor(10.0, 0.041), rel=1e-12)
    # correct factor: 3/4 of it
    assert t.eq_2_59_second_factor(slab.width, rl.kappa1(rail), "delta0") == pytest.approx(0.75 * si, rel=1e-14)
    # "approximately two" holds for eq. 2.55's (kappa1/64)^(1/4) = 1/4.5 ft^-1:
    assert t.eq_2_59_second_factor(10.0, 64 / 4.5**4) == pytest.approx(10 / 4.5)


@pytest.fixture
def tie_system():
    rail = RailParameters(50.0, 4.2e6, 2.0e7, 0.2)
    ties = t.smeared_tie_parameters(2.6, 0.3, 0.75, 400.0, 5.0e6, 2.5e7, 0.15, 0.75)
    return rail, ties


def test_eq_2_57_is_kx_integral_of_eq_2_56(tie_system):
    # at omega = 0 the rail factor of 2.56 equals the 2.57 integrand exactly
    rail, ties = tie_system
    m = t.tie_cross_modes(ties, 3)
    val = integrate.quad(
        lambda k: t.eq_2_56_force_spectrum(k, 0.0, rail, ties, m["gamma"], m["psi_y0"]).sum(), -np.inf, np.inf, epsrel=1e-12
    )[0] / (2 * math.pi)
    assert ties.width * val == pytest.approx(t.eq_2_57_integrated_spectrum(0.0, rail, ties, m["gamma"], m["psi_y0"]), rel=1e-9)


def test_eq_2_58_vs_2_57(tie_system):
    rail, ties = tie_system
    g, psi = [0.0], [1.0]
    omega = np.array([0.0, 50.0, 300.0])
    e57 = t.eq_2_57_integrated_spectrum(omega, rail, ties, g, psi)
    e58 = t.eq_2_58_integrated_spectrum(omega, rail, ties, g, psi)
    d = rail.fastener_loss_factor
    exact = rl.rail_wavenumber_integral(rl.kappa1(rail), d)
    np.testing.assert_allclose(e58 / e57, (rl.kappa1(rail) / 64) ** 0.25 / ((1 + d**2) * exact), rtol=1e-12)
    # = 4/3 / (1 + 0.198 d^2 + ...) -> 1.32 for d = 0.2
    assert (e58 / e57)[0] == pytest.approx(1.3227, abs=1e-3)
    np.testing.assert_allclose(t.eq_2_58_integrated_spectrum(omega, rail, ties, g, psi, form="corrected"), e57)


def test_eq_2_59_is_first_mode_of_2_58(tie_system):
    rail, ties = tie_system
    omega = np.linspace(0.0, 400.0, 9)
    e58 = t.eq_2_58_integrated_spectrum(omega, rail, ties, [0.0], [1.0])
    omega_os = math.sqrt(ties.support_stiffness / ties.mass_per_area)
    e59 = t.eq_2_59_integrated_spectrum(omega, omega_os, ties.support_loss_factor, ties.width, rl.kappa1(rail))
    np.testing.assert_allclose(e59, e58, rtol=1e-13)
    # first factor = SDOF T_F^2 of eq. 2.47
    tf2 = omega_os**4 * (1 + 0.15**2) / ((omega**2 - omega_os**2) ** 2 + 0.15**2 * omega_os**4)
    np.testing.assert_allclose(e59 / t.eq_2_59_second_factor(ties.width, rl.kappa1(rail)), tf2, rtol=1e-12)


def test_higher_cross_mode_peaks(tie_system):
    rail, ties = tie_system
    m = t.tie_cross_modes(ties, 2)
    w2 = m["omega"][2]
    # eq. 2.58 has a resonance at the first elastic cross-mode
    near = t.eq_2_58_integrated_spectrum(np.array([0.9 * w2, w2, 1.1 * w2]), rail, ties, m["gamma"], m["psi_y0"])
    assert near[1] > near[0] and near[1] > near[2]


def test_eq_2_56_printed_formula_by_hand(tie_system):
    # eq. 2.56 as printed, evaluated here with complex arithmetic at kx != 0, w != 0, three modes:
    #   w_or^4 (1 + dr^2) psi^2 / |w_or^2 (1 - j dr) + EI/rho_r kx^4 - w^2|^2
    #   * w_os^4 (1 + ds^2) / |w_os^2 (1 - j ds) + D/rho_s gamma^4 - w^2|^2
    # The rail factor is |K_r* / (EI k^4 - rho_r w^2 + K_r*)|^2, the force transmissibility of the rail on its
    # fasteners (Euler-Bernoulli); the tie factor at gamma = 0 is the SDOF |T_F|^2 of eq. 2.47.
    rail, ties = tie_system
    m = t.tie_cross_modes(ties, 3)
    g, psi = np.asarray(m["gamma"]), np.asarray(m["psi_y0"])
    wor2 = rail.fastener_stiffness / rail.mass_per_length
    wos2 = ties.support_stiffness / ties.mass_per_area
    dr, ds = rail.fastener_loss_factor, ties.support_loss_factor
    for kx, w in ((0.7, 120.0), (2.0, 400.0), (0.1, 0.5 * math.sqrt(wos2))):
        got = t.eq_2_56_force_spectrum(kx, w, rail, ties, g, psi)
        rail_f = wor2**2 * (1 + dr**2) / abs(wor2 * (1 - 1j * dr) + rail.bending_stiffness / rail.mass_per_length * kx**4 - w**2) ** 2
        tie_f = wos2**2 * (1 + ds**2) / np.abs(wos2 * (1 - 1j * ds) + ties.bending_stiffness / ties.mass_per_area * g**4 - w**2) ** 2
        np.testing.assert_allclose(got, rail_f * psi**2 * tie_f, rtol=1e-12)
        kr = rail.fastener_stiffness * (1 - 1j * dr)
        assert rail_f == pytest.approx(abs(kr / (rail.bending_stiffness * kx**4 - rail.mass_per_length * w**2 + kr)) ** 2, rel=1e-12)
        tf2 = wos2**2 * (1 + ds**2) / ((w**2 - wos2) ** 2 + ds**2 * wos2**2)  # eq. 2.47 squared
        assert tie_f[0] == pytest.approx(tf2, rel=1e-12) and g[0] == 0.0


def test_eq_2_57_printed_formula_with_quad(tie_system):
    # eq. 2.57 as printed at w != 0 with three modes; its kx integral by scipy quad here:
    #   sum_n (1 + ds^2)(1 + dr^2) L psi_n^2 / ((1 - w^2/w_os^2 + D gamma_n^4/K_s)^2 + ds^2)
    #   * (1/2pi) int dk / ((1 + k^4/kappa1)^2 + dr^2)
    rail, ties = tie_system
    m = t.tie_cross_modes(ties, 3)
    g, psi = np.asarray(m["gamma"]), np.asarray(m["psi_y0"])
    k1 = rail.fastener_stiffness / rail.bending_stiffness
    dr, ds = rail.fastener_loss_factor, ties.support_loss_factor
    integral = 2 * integrate.quad(lambda k: 1 / ((1 + k**4 / k1) ** 2 + dr**2), 0, np.inf, epsabs=0, epsrel=1e-12)[0] / (2 * math.pi)
    omega = np.array([30.0, 150.0, float(m["omega"][2]), 900.0])
    wos2 = ties.support_stiffness / ties.mass_per_area
    den = (1 - omega[:, None] ** 2 / wos2 + ties.bending_stiffness / ties.support_stiffness * g**4) ** 2 + ds**2
    expected = np.sum((1 + ds**2) * (1 + dr**2) * ties.width * psi**2 / den, axis=1) * integral
    np.testing.assert_allclose(t.eq_2_57_integrated_spectrum(omega, rail, ties, g, psi), expected, rtol=1e-10)
    # Away from w = 0 the kx integral of eq. 2.56 is not eq. 2.57 (which drops -rho_r w^2 from the rail
    # factor, the chaining of §2.10, valid well below the rail resonance). Their ratio is the ratio of the
    # rail integrals int |K*/(EI k^4 + c)|^2 dk at c = K* - rho w^2 and at c = K*, in closed form
    # (partial fractions, see tests/models/test_rail.py): Im(c^(-3/4))/Im(c), here at w = 0.3 w_or.
    wor = math.sqrt(rail.fastener_stiffness / rail.mass_per_length)
    w = 0.3 * wor
    v = integrate.quad(lambda k: t.eq_2_56_force_spectrum(k, w, rail, ties, g, psi).sum(), -np.inf, np.inf, epsabs=0, epsrel=1e-11)[0] / (
        2 * math.pi
    )
    e57 = float(t.eq_2_57_integrated_spectrum(w, rail, ties, g, psi))
    kr = rail.fastener_stiffness * (1 - 1j * dr)

    def shape(c):
        return np.imag(c**-0.75) / np.imag(c)

    assert ties.width * v / e57 == pytest.approx(shape(kr - rail.mass_per_length * w**2) / shape(kr), rel=1e-8)
