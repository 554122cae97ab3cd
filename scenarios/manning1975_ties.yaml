# Case 1 of Manning, Hyland & Tocci (1975), UMTA-MA-06-0025-75-13, with the slab
# cut into floating ties (§2.10): the same mass, cross-track bending stiffness and
# support per unit area, but no along-track bending or twisting stiffness. Ties
# 2 ft wide at 2 ft spacing tile the slab exactly.
schema_version: 1
name: manning1975_ties
title: "Manning 1975 case 1 cut into floating ties (§2.10)"
description: >
  10 ft ties, 2 ft wide at 2 ft centres (the 1 ft thick Appendix A slab sawn across
  the track): tie mass 150 lb/ft^2 x 10 ft x 2 ft = 3000 lb, cross-track EI =
  D x 2 ft with D = E h^3/12 = 4.2e7 lbf ft, pads giving the same 62.8 rad/s
  rigid-body resonance. Rail and fasteners as case 1.
track:
  system: floating_ties
  ties:
    length: "10 ft"
    width: "2 ft"
    spacing: "2 ft"
    mass: "3000 lb"
    bending_stiffness: "8.4e7 lbf*ft^2"
    poisson_ratio: 0.15
  support:
    resonance_frequency: "62.8 rad/s"
    damping:
      loss_factor: 0.1
  rail:
    mass_per_length: "34 lb/ft"
    bending_stiffness: "1.02e7 lbf*ft^2"
    position: "2.646 ft"
    section_modulus: "14.8 in^3"   # assumed, base of a 100 lb/yd rail (I = 49 in^4, Appendix A)
    fastener:
      kappa1: "0.0410 ft^-4"
      loss_factor: 0.2
train:
  # Not in Appendix A. A loaded two-truck transit car of the New York type: about
  # 120,000 lb loaded on 4 axles (assumption), with the §3.7 geometry (Fig. 3.14).
  axle_load: "30000 lbf"
  axle_spacing: "6 ft + 10 in"
  neighbouring_truck_distance: "15 ft"
  car_length: "60 ft"
  cars: 2
  speeds: ["58.8 ft/s", "63.8 ft/s"]
limits:
  rail_deflection: "0.25 in"       # assumed design limit (§4 leaves it to "safety and ride comfort")
  rail_bending_stress: "25 ksi"    # assumed allowable for the rail steel
  target_resonance: "10 Hz"
frequency:
  min: "1 Hz"
  max: "500 Hz"
  points: 400
  spacing: log
