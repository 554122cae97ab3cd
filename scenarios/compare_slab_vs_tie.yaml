# Slab versus tie: the four Manning, Hyland & Tocci (1975) designs side by side
# (UMTA-MA-06-0025-75-13, §2.9-§2.11 and §4). All four share the slab mass per
# area (150 lb/ft^2), the 62.8 rad/s support resonance and the support loss
# factor 0.1, so the single-degree-of-freedom model sees one and the same design;
# only the exact model tells them apart.
schema_version: 1
kind: comparison
name: compare_slab_vs_tie
title: "Slab versus tie: rigid-slab model, continuous slabs and floating ties (Manning 1975)"
description: >
  The SDOF-only design of §2.9, the continuous floating slab of case 1, the
  stiffer slab of case 2 (coincidence near 200 Hz, §2.7) and the case 1 slab
  cut into floating ties (§2.10), computed on one frequency grid. Insertion-loss
  differences refer to case 1.
designs:
  - file: manning1975_sdof.yaml
    label: SDOF only
  - file: manning1975_case1.yaml
    label: Slab case 1
  - file: manning1975_case2.yaml
    label: Slab case 2
  - file: manning1975_ties.yaml
    label: Floating ties
reference: manning1975_case1
frequency:
  min: "1 Hz"
  max: "500 Hz"
  points: 400
  spacing: log
report:
  paper: A4
