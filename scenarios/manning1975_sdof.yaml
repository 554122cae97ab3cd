# Single-degree-of-freedom example of Manning, Hyland & Tocci (1975),
# UMTA-MA-06-0025-75-13, Appendix A and §2.9: rigid slab of 150 lb/ft^2, 10 ft
# wide, on supports with solid damping (eq. 2.47) tuned to 62.8 rad/s.
schema_version: 1
name: manning1975_sdof
title: "Manning 1975 rigid-slab (SDOF) example"
description: >
  The state-of-the-art design model of §1.3 and §2.9: the slab is a rigid mass
  on its supports. Parameters from Appendix A of the 1975 report.
track:
  slab:
    mass_per_area: "150 lb/ft^2"
    width: "10 ft"
  support:
    resonance_frequency: "62.8 rad/s"
    damping:
      loss_factor: 0.1
frequency:
  min: "1 Hz"
  max: "500 Hz"
  points: 400
  spacing: log
report:
  paper: A4
