# New York City IND line, Parsons Boulevard - 169th Street, inbound express track:
# the floating slab measured in §3 of Manning, Hyland & Tocci (1975),
# UMTA-MA-06-0025-75-13. Every number below is quoted from §3 unless marked.
schema_version: 1
name: nyc_parsons_1975
title: "NYCTA IND line floating slab, Parsons Blvd – 169th St (1975 field study)"
description: >
  Four 50-ft slab sections (200 ft) on Consolidated Kinetics KIP-8802 pads, later
  fitted with Transidampers at 10 ft centres. The SDOF model of the slab with the
  measured 16 Hz resonance and the laboratory pad damping (2 to 2.4 % of critical),
  compared with the damping implied by the measured -6.3 dB insertion loss at resonance.
track:
  slab:
    # Not stated in the text (Figs. 3.2/3.3 are lost). Implied by §3.2's
    # "2.5e7 lbf/ft" read as the stiffness of one 50-ft section at 16 Hz
    # (docs/errata.md E-F1); it sets only the derived masses and stiffnesses,
    # never a transmissibility or an insertion loss.
    mass_per_length: "1592 lb/ft"
    width: "10 ft"        # single-track slab width, as Appendix A (assumption)
  support:
    resonance_frequency: "16 Hz"   # measured, §3.2/§3.6 (with train load and air)
    damping:
      damping_ratio: 0.022         # laboratory pad damping 2-2.4 % of critical, §3.8 (mid-range)
train:
  axle_spacing: "6 ft + 10 in"     # truck wheel-to-wheel distance, §3.7 / Fig. 3.14
  neighbouring_truck_distance: "15 ft"
  car_length: "60 ft"
  cars: 10                         # 600 ft trains of 60 ft cars, §3.3
  speeds: ["58.8 ft/s", "63.8 ft/s"]   # 17:34 and 17:47 passbys, Fig. 3.13A/C
field:
  source: "Manning, Hyland & Tocci (1975), §3.2-§3.9"
  measured_resonance: "16 Hz"
  predicted_resonance: "14 Hz"     # from laboratory pad stiffness, without train mass and entrained air
  measured_insertion_loss_at_resonance_db: -6.3
  stated_damping_ratio: 0.30       # "would indicate a damping that is 30 % of critical", §3.8
  laboratory_damping_ratio: [0.020, 0.024]
  pad_stiffness: "12000 lbf/in"    # at slab weight, §3.8
  pad_stiffness_range: ["10740 lbf/in", "30650 lbf/in"]
  section_length: "50 ft"
  slab_length: "200 ft"
  train_length: "600 ft"
frequency:
  min: "0.5 Hz"
  max: "2000 Hz"
  points: 500
  spacing: log
report:
  paper: Letter
