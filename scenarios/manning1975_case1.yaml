# Case 1 of Manning, Hyland & Tocci (1975), UMTA-MA-06-0025-75-13: the Appendix A
# floating slab with a single rail (Figs. 2.3, 2.12, 2.14). No coincidence.
schema_version: 1
name: manning1975_case1
title: "Manning 1975 case 1: Appendix A floating slab, no coincidence"
description: >
  Bernoulli-Euler rail (34 lb/ft, EI = 1.02e7 lbf ft^2) on continuous fasteners
  (kappa1 = 0.0410 ft^-4, loss factor 0.2), one rail 2.646 ft from the edge of a
  10 ft wide, 1 ft thick concrete slab (150 lb/ft^2, E = 3.5e6 psi, Poisson 0.15) on
  supports tuned to 62.8 rad/s with loss factor 0.1 (Appendix A).
track:
  slab:
    mass_per_area: "150 lb/ft^2"
    width: "10 ft"
    thickness: "1 ft"
    youngs_modulus: "5.04e8 lbf/ft^2"   # = 3.5e6 psi; D = E h^3/12 (Poisson factor neglected, as the report does)
    poisson_ratio: 0.15
  support:
    resonance_frequency: "62.8 rad/s"
    damping:
      loss_factor: 0.1
  rail:
    mass_per_length: "34 lb/ft"
    bending_stiffness: "1.02e7 lbf*ft^2"
    position: "2.646 ft"
    fastener:
      kappa1: "0.0410 ft^-4"
      loss_factor: 0.2
frequency:
  min: "1 Hz"
  max: "500 Hz"
  points: 400
  spacing: log
report:
  paper: A4
