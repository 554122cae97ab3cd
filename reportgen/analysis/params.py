"""Scenario -> the plain-SI parameter records of the physics core."""

from __future__ import annotations

from reportgen.analysis.common import support_stiffness_per_area
from reportgen.models.parameters import RailParameters, SlabParameters
from reportgen.scenario import Scenario


def rail_parameters(sc: Scenario) -> RailParameters:
    """The rail record; K_r from ``fastener.stiffness_per_length`` or ``kappa1 * EI`` (eq. 2.2d)."""
    r = sc.track.rail
    ei = r.bending_stiffness_si
    f = r.fastener
    kr = f.stiffness_per_length.si if f.stiffness_per_length is not None else f.kappa1.si * ei
    return RailParameters(r.mass_per_length.si, ei, kr, f.loss_factor)


def slab_parameters(sc: Scenario) -> SlabParameters:
    """The slab record (eq. 2.5b: K_s from the scenario's support description).

    The support loss factor is the scenario's solid-damping loss factor; a viscous
    damping ratio is converted at the slab resonance (eq. 2.48, delta_s = 2 zeta_s),
    the only frequency-independent choice the wavenumber-domain models admit.
    """
    s = sc.track.slab
    d = sc.track.support.damping
    if d.loss_factor is not None:
        eta = d.loss_factor
    elif d.damping_ratio is not None:
        eta = 2.0 * d.damping_ratio
    else:
        raise ValueError("a frequency-dependent damping table is not supported by the full floating-slab model")
    return SlabParameters(s.mass_per_area_si, s.bending_stiffness_si, s.width.si, s.poisson_ratio,
                          support_stiffness_per_area(sc), eta, sc.track.rail.position.si)


def tie_parameters(sc: Scenario) -> SlabParameters:
    """Floating ties smeared into an orthotropic plate (§2.10) as a SlabParameters record:
    rho_s = m/(l a), D = D_y = EI/a (cross-track only), K_s per area, width = tie length."""
    t = sc.track.ties
    d = sc.track.support.damping
    eta = d.loss_factor if d.loss_factor is not None else 2.0 * d.damping_ratio
    return SlabParameters(t.mass_per_area_si, t.cross_bending_stiffness_per_length_si, t.length.si, t.poisson_ratio,
                          support_stiffness_per_area(sc), eta, sc.track.rail.position.si)
