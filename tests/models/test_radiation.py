"""Tests of reportgen.models.radiation (eq. 2.43-2.46 of the 1975 report) against independent values:
the ideal-gas characteristic impedance of air and the plane-radiator closed form W = rho0 c0 S <v^2>."""

import numpy as np
import pytest

from reportgen.models import radiation as rad


def test_rho0_c0_of_air_from_the_ideal_gas():
    # dry air, 20 C, 1 atm: rho0 = p/(R T), c0 = sqrt(gamma R T), R = 287.05 J/(kg K), gamma = 1.4
    # (Kinsler & Frey, Fundamentals of Acoustics, 4th ed., App. A10: 1.21 kg/m^3, 343 m/s, 415 rayl)
    p, r_air, t, gamma = 101325.0, 287.05, 293.15, 1.4
    rho0, c0 = p / (r_air * t), np.sqrt(gamma * r_air * t)
    assert rad.RHO0_C0_AIR == pytest.approx(rho0 * c0, rel=5e-4)
    assert rad.RHO0_C0_AIR == pytest.approx(413.0, abs=0.5)  # the "413" of the report figures


def test_plane_radiator_power():
    # sigma = 1: a large baffled piston of area S = 6 m^2 with rms velocity 2 mm/s radiates rho0 c0 S v^2
    s, v = 6.0, 2e-3
    assert float(rad.radiated_power_from_velocity(s * v**2)) == pytest.approx(413.2128 * s * v**2, rel=1e-12)
    # radiation efficiency scales it linearly
    assert float(rad.radiated_power_from_velocity(s * v**2, 0.25)) == pytest.approx(0.25 * 413.2128 * s * v**2)


def test_eq_2_46_equals_eq_2_43_for_a_rigid_slab():
    # A rigid slab of area S in translation with displacement amplitude w on supports K_s (1 - j delta):
    # floor pressure K_s (1 - j delta) w, so Pi_F = S K_s^2 (1 + delta^2) w^2; velocity omega w, so by
    # eq. 2.43 with sigma = 1: W = rho0 c0 S omega^2 w^2 (hand-evaluated, independent of eq. 2.46).
    s, w, ks, delta = 30.0, 1e-6, 2.9e6, 0.3
    omega = 2 * np.pi * np.array([10.0, 80.0, 200.0])
    pi_f = s * ks**2 * (1 + delta**2) * w**2
    expected = 413.2128 * s * omega**2 * w**2
    np.testing.assert_allclose(rad.radiated_power(omega, pi_f, ks, delta), expected, rtol=1e-12)
    # and with a radiation efficiency below 1
    np.testing.assert_allclose(rad.radiated_power(omega, pi_f, ks, delta, sigma_rad=0.1), 0.1 * expected, rtol=1e-12)
