# Design sweep on case 1 of Manning, Hyland & Tocci (1975): slab resonance on its
# supports (8-25 Hz, the §4 recommendation) x support loss factor (0.05-0.5), and
# the design that minimises the band-weighted exact integrated floor-force spectrum
# Pi_F over 10-175 Hz (§2.11) subject to the design checks.
schema_version: 1
kind: sweep
name: sweep_resonance_damping
title: "Case 1 slab: resonance x support damping sweep"
description: >
  Full floating-slab model (exact wavenumber-domain solution) of the Appendix A slab,
  varying the support stiffness through the rigid-slab resonance f_os and the support
  loss factor. Pi_F is band-averaged over 10-175 Hz on a 60-point grid (§2.11).
base: manning1975_case1.yaml
frequency:
  min: "10 Hz"
  max: "180 Hz"
  points: 60
  spacing: log
metrics: [pi_f_10_175_db, il_exact_10_175_db, exact_il_31_5_db, sdof_il_31_5_db, rail_deflection_m, all_checks_passed]
sweep:
  grid:
    - path: track.support.resonance_frequency
      from: "8 Hz"
      to: "25 Hz"
      points: 6
      spacing: log
    - path: track.support.damping.loss_factor
      from: 0.05
      to: 0.5
      points: 5
      spacing: log
  optimise:
    metric: pi_f_10_175_db
    variables:
      - path: track.support.resonance_frequency
        low: "8 Hz"
        high: "25 Hz"
      - path: track.support.damping.loss_factor
        low: 0.05
        high: 0.5
    seed: 7
    population: 5
    max_generations: 6
    constraints: [resonance_range, rail_deflection, coincidence]
report:
  paper: A4
