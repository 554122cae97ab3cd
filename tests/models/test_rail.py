"""Tests of the uncoupled rail (eq. 2.2) and its point receptance."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import quad

from reportgen.models import rail as rl


def _numeric_receptance(rail, omega):
    """(1/2 pi) int dk / (EI k^4 + Kr* - rho w^2), by adaptive quadrature (even integrand)."""
    kr = rail.fastener_stiffness * (1 - 1j * rail.fastener_loss_factor)
    c = kr - rail.mass_per_length * omega**2

    def part(k, fn):
        return fn(1.0 / (rail.bending_stiffness * k**4 + c))

    kw = dict(epsabs=0.0, epsrel=1e-12, limit=500)
    re = quad(part, 0, np.inf, args=(np.real,), **kw)[0]
    im = quad(part, 0, np.inf, args=(np.imag,), **kw)[0]
    return (re + 1j * im) / np.pi


@pytest.mark.parametrize("f", [0.0, 20.0, 50.0, 100.0, 100.3, 150.0, 300.0, 1000.0])
def test_point_receptance_vs_numerical_inverse_fourier(case1, f):
    rail, _ = case1
    w = 2 * np.pi * f
    assert np.allclose(rl.point_receptance(rail, w), _numeric_receptance(rail, w), rtol=1e-9, atol=0)


def test_static_hetenyi(case1):
    # Hetenyi, Beams on Elastic Foundation (1946): w0 = P beta / (2 k), beta = (k / 4EI)^(1/4)
    rail, _ = case1
    r0 = dataclasses.replace(rail, fastener_loss_factor=0.0)
    beta = (r0.fastener_stiffness / (4 * r0.bending_stiffness)) ** 0.25
    np.testing.assert_allclose(rl.point_receptance(r0, 0.0), beta / (2 * r0.fastener_stiffness), rtol=1e-14)


def test_undamped_far_field_form(case1):
    # above omega_or, light damping: (-1 + j) / (4 EI |k_r|^3) (near field + outgoing wave, cf. eq. 2.17a)
    rail, _ = case1
    r0 = dataclasses.replace(rail, fastener_loss_factor=1e-10)
    w = 3 * rl.natural_frequency(r0)
    kr = rl.free_wavenumber4(r0, w) ** 0.25
    np.testing.assert_allclose(rl.point_receptance(r0, w), (-1 + 1j) / (4 * r0.bending_stiffness * kr**3), rtol=1e-8)


def test_dispersion_eq_2_2(case1):
    rail, _ = case1
    wor = rl.natural_frequency(rail)
    assert rl.free_wavenumber4(rail, wor) == pytest.approx(0.0, abs=1e-12)
    k = np.linspace(0, 5, 11)
    w = rl.dispersion_frequency(rail, k)
    np.testing.assert_allclose(rl.free_wavenumber4(rail, w), k**4, atol=1e-10)
    # Appendix A: kappa1 = 0.0410 ft^-4 and omega_or / omega_os = 10 (Fig. 2.3, §2.6.1)
    assert rl.kappa1(rail) * 0.3048**4 == pytest.approx(0.0410, rel=1e-12)
    assert wor / 62.8 == pytest.approx(10.0, rel=5e-3)


def test_impedance_definition(case1):
    rail, _ = case1
    w = np.array([100.0, 1000.0])
    z = rl.point_impedance(rail, w)
    np.testing.assert_allclose(z * (-1j * w) * rl.point_receptance(rail, w), 1.0, rtol=1e-14)
