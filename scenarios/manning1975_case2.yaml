# Case 2 of Manning, Hyland & Tocci (1975), UMTA-MA-06-0025-75-13: the Appendix A
# slab with its bending rigidity increased by 40 % (Figs. 2.13, 2.15): coincidence near 200 Hz.
schema_version: 1
name: manning1975_case2
title: "Manning 1975 case 2: slab bending rigidity +40 %, coincidence near 200 Hz"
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
    youngs_modulus: "7.056e8 lbf/ft^2"  # 1.4 x 5.04e8: slab bending rigidity increased by 40 % (§2.6.1, Fig. 2.13)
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
