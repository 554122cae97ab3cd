"""Passage frequencies against Fig. 3.13 of Manning et al. (1975).

Train of Fig. 3.14 (§3.7): truck wheel-to-wheel distance 6 ft 10 in, car
length 60 ft, neighbouring-truck distance 15 ft. Printed values:
Fig. 3.13A, V = 58.8 ft/s: wheel 8.6 Hz, near truck pair 3.9 Hz, car 0.98 Hz;
Fig. 3.13C, V = 63.8 ft/s: wheel 9.35 Hz, near truck pair 4.25 Hz, car 1.06 Hz.
Tolerance: half a unit of the last printed digit, except the 9.35 Hz wheel
value of Fig. 3.13C, which computes to 63.8/6.8333 = 9.337 Hz (printed value
off by 0.013 Hz, see docs/errata.md).
"""

import pytest

from reportgen.models import passage as pa

FT = 0.3048
A, DNT, LC = (6 + 10 / 12) * FT, 15 * FT, 60 * FT


def test_fig_3_13a():
    f = pa.passage_frequencies(58.8 * FT, A, DNT, LC)
    assert f["wheel"] == pytest.approx(8.6, abs=0.05)
    assert f["near_truck_pair"] == pytest.approx(3.9, abs=0.05)
    assert f["car"] == pytest.approx(0.98, abs=0.005)


def test_fig_3_13c():
    f = pa.passage_frequencies(63.8 * FT, A, DNT, LC)
    assert f["near_truck_pair"] == pytest.approx(4.25, abs=0.005)
    assert f["car"] == pytest.approx(1.06, abs=0.005)
    # printed 9.35 Hz; 63.8 / (6 + 10/12) = 9.3366 Hz
    assert f["wheel"] == pytest.approx(63.8 / (6 + 10 / 12), rel=1e-12)
    assert f["wheel"] == pytest.approx(9.35, abs=0.015)
    assert abs(f["wheel"] - 9.35) > 0.005  # the erratum is real


def test_unit_independence():
    # frequencies depend only on V/l: same in ft and m
    f_si = pa.passage_frequencies(58.8 * FT, A, DNT, LC)
    f_ft = pa.passage_frequencies(58.8, 6 + 10 / 12, 15.0, 60.0)
    for k in f_si:
        assert f_si[k] == pytest.approx(f_ft[k], rel=1e-14)


def test_critical_speed():
    # 8 Hz slab (lower limit of §4) excited by wheel passage at V = 8 * a
    assert pa.critical_speed(8.0, A) == pytest.approx(8.0 * A)
    assert pa.passage_frequency(pa.critical_speed(8.0, A), A) == pytest.approx(8.0)


def test_flags():
    f = pa.passage_frequencies(58.8 * FT, A, DNT, LC)
    # 8.6 Hz is 0.104 octave above 8 Hz; 3.92 Hz is 1.03 octave below
    flags = pa.flag_near_resonance(f, 8.0)
    assert flags == {"wheel": True, "near_truck_pair": False, "car": False}
    # inside the 1/3-octave band centred on 16 Hz (NYC slab, §3.5)? none
    assert not any(pa.flag_near_resonance(f, 16.0, octaves=1 / 6).values())
    # 2nd harmonic of the truck-pair frequency, 7.84 Hz, is near 8 Hz
    assert pa.flag_near_resonance(f, 8.0, harmonics=2)["near_truck_pair"]
    arr = pa.flag_near_resonance([7.0, 8.0, 12.0], 8.0)
    assert arr.tolist() == [True, True, False]
    assert pa.octave_distance(10.0 * 2 ** (1 / 3), 10.0) == pytest.approx(1 / 3)
