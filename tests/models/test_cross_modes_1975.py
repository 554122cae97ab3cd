"""Tests of reportgen.models.cross_modes_1975 (eq. 2.4, 2.6, 2.7 of the 1975 report) against
independent values: hand-evaluated closed forms and the free-free beam roots (Blevins 1979)."""

import numpy as np
import pytest

from reportgen.models import cross_modes_1975 as cm
from reportgen.models.slab_1975 import derived_parameters

# Free-free beam roots gamma L of cos x cosh x = 1, modes 1..5 (Blevins, Formulas for Natural
# Frequency and Mode Shape, 1979, Table 8-1).
BLEVINS = np.array([4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597])


def test_eq_2_4_at_zero_wavenumber_approximates_free_free_roots():
    # eq. 2.4 at kx = 0: (n - 1/2) pi / L, within 0.4 % of the exact roots
    g = cm.cross_wavenumber(0.0, np.arange(2, 7), 1.0)
    np.testing.assert_allclose(g, BLEVINS, rtol=4e-3)
    assert cm.cross_wavenumber(0.0, 1, 3.0) == 0.0


def test_eq_2_4_coefficients_reproduce_gamma4():
    # gamma_n^4 = c_n + 2 m^2 kx^2 with m = n pi/L, c_n = ((n - 1/2) pi/L)^4 (eq. 2.4 to the 4th power)
    L, kx = 2.5, np.array([0.0, 0.7, 3.0])
    for n in (2, 3, 5):
        c, m2 = cm.cross_wavenumber4_coefficients(n, L)
        assert c == pytest.approx(((n - 0.5) * np.pi / L) ** 4, rel=1e-14)
        assert m2 == pytest.approx((n * np.pi / L) ** 2, rel=1e-14)
        np.testing.assert_allclose(c + 2 * m2 * kx**2, cm.cross_wavenumber(kx, n, L) ** 4, rtol=1e-13)
    assert cm.cross_wavenumber4_coefficients(1, L) == (0.0, 0.0)


def test_mode_number_checked():
    with pytest.raises(ValueError):
        cm.cross_wavenumber(0.0, 0, 1.0)
    with pytest.raises(ValueError):
        cm.mode_shape_large_kx(0.0, 1, 1.0)


def test_cross_wavenumber_and_cut_on(case1):
    rail, slab = case1
    p = derived_parameters(rail, slab)
    L = slab.width
    # eq. 2.4 at kx = 0: gamma_n = (n - 1/2) pi / L (free-free beam: 4.730/L ~ 1.5 pi/L)
    assert float(cm.cross_wavenumber(0.0, 2, L)) == pytest.approx(1.5 * np.pi / L, rel=1e-12)
    assert float(cm.cross_wavenumber(3.0, 1, L)) == 0.0
    # alpha^4 = kx^4 + gamma^4 (B.5): hand value for n = 2, kx L = 4
    kx = 4.0 / L
    g4 = (2 * np.pi / L) ** 4 * (0.75**4 + 2 * (4.0 / (2 * np.pi)) ** 2)
    assert float(cm.alpha_times_width(kx, 2, L)) == pytest.approx((4.0**4 + g4 * L**4) ** 0.25, rel=1e-12)
    # eq. 2.6 equals the frequency where alpha^4 (eq. 2.5a) = gamma_n^4(0)
    for n in (2, 3):
        w = cm.cut_on_frequency(n, L, p.omega_os, p.omega_or, p.kappa2)
        g4 = ((n - 0.5) * np.pi / L) ** 4
        assert p.kappa2 * (w**2 - p.omega_os**2) / p.omega_or**2 == pytest.approx(g4, rel=1e-12)
    assert float(cm.cut_on_frequency(1, L, p.omega_os, p.omega_or, p.kappa2)) == p.omega_os


def test_mode_shape_limit_normalisation():
    L = 3.0
    y = np.linspace(0, L, 20001)
    psi = cm.mode_shape_large_kx(y, 2, L)
    assert psi[0] == -1.0  # normalised to -1 at the free edge, as printed (Figs. 2.4/2.5)
    # printed shape has norm L/2, not the L of eq. 2.8b; "unit" restores L
    assert np.trapezoid(psi**2, y) == pytest.approx(L / 2, rel=1e-6)
    assert np.trapezoid(cm.mode_shape_large_kx(y, 3, L, "unit") ** 2, y) == pytest.approx(L, rel=1e-6)


def test_mode_shape_large_kx_against_exact_strip_modes(case1):
    # eq. 2.7 is the large-kx limit of the exact cross-modes (eq. B.3/B.4, solved by Hermite-cubic FE,
    # reportgen.models.strip_modes, itself checked against the roots of the exact frequency determinant).
    # With the eq. 2.8b norm ("unit") the rms difference over the width shrinks as kx L grows: measured
    # j = 2: 0.170 -> 0.042, j = 3: 0.231 -> 0.047 (kx L = 3 -> 30); bounds 0.05 and a factor 3.
    from reportgen.models.strip_modes import StripModes

    _, slab = case1
    L = slab.width
    sm = StripModes(slab, n_elements=64)
    y = np.linspace(0, L, 401)
    p = sm.psi_at(sm.solve(np.array([3.0, 30.0]) / L), y)
    for n in (2, 3):
        ref = cm.mode_shape_large_kx(y, n, L, "unit")
        rms = np.sqrt(np.mean((p[:, :, n] - ref) ** 2, axis=1))
        assert rms[1] < 0.05 and rms[1] < rms[0] / 3
        # edge value: as printed (-1, "edge") and -sqrt 2 with the eq. 2.8b norm; the exact modes at
        # kx L = 30 have psi(0) < 0 like eq. 2.7 (Figs. 2.4/2.5)
        assert cm.mode_shape_large_kx(0.0, n, L) == -1.0 and p[1, 0, n] < 0
    # several modes at once: shape n.shape + y.shape
    assert cm.mode_shape_large_kx(y, np.array([2, 3, 4]), L).shape == (3, y.size)


def test_slab_mode_frequency_limits():
    # Hand values (no code under test on the right-hand side): D = 2e7 N m, K_s = 4e6 N/m^3,
    # rho_s = 500 kg/m^2, L = 3 m.
    d, ks, rho, width = 2.0e7, 4.0e6, 500.0, 3.0
    # kx = 0, mode 1 (gamma_1 = 0): the rigid-slab resonance sqrt(K_s/rho_s) (eq. 2.5b)
    assert cm.slab_mode_frequency(0.0, 1, width, d, ks, rho)[()] == pytest.approx(np.sqrt(ks / rho), rel=1e-15)
    # kx = 0, mode n: omega^2 = omega_os^2 + (D/rho)(pi (n - 1/2)/L)^4, the cut-on of eq. 2.6 with eq. 2.5c
    for n in (2, 3, 4):
        want = np.sqrt(ks / rho + d / rho * (np.pi * (n - 0.5) / width) ** 4)
        assert cm.slab_mode_frequency(0.0, n, width, d, ks, rho)[()] == pytest.approx(want, rel=1e-13)
    # large kx, mode 1: the bending of a beam on a foundation, omega^2 -> (D kx^4 + K_s)/rho
    kx = 40.0
    assert cm.slab_mode_frequency(kx, 1, width, d, ks, rho)[()] == pytest.approx(np.sqrt((d * kx**4 + ks) / rho), rel=1e-15)
