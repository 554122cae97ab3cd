r"""Static-load passage frequencies of a train (§3.7 and Fig. 3.13 of [1]_).

The passage of the static axle loads past a point of the track produces
low-frequency vibration at the frequencies :math:`f = V/\ell` associated with
the characteristic lengths :math:`\ell` of the train (Fig. 3.14 of [1]_):

* wheel passage, :math:`\ell` = axle spacing within a truck (6 ft 10 in);
* near-truck-pair passage, :math:`\ell` = distance between the neighbouring
  trucks of adjoining cars (15 ft);
* car passage, :math:`\ell` = car length (60 ft).

Checked against the values printed in Fig. 3.13 of [1]_ (see the tests): at
58.8 ft/s, 8.6 / 3.9 / 0.98 Hz; at 63.8 ft/s, 9.35 / 4.25 / 1.06 Hz (the
last wheel value computes to 9.34 Hz; see ``docs/errata.md``).
§4 of [1]_ sets the lower limit of 8 Hz on the slab resonance because of these
frequencies; :func:`flag_near_resonance` says which of them fall close to a
resonance.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reportgen.models.arrays import FloatArray, FloatOrArray

__all__ = [
    "passage_frequency",
    "passage_frequencies",
    "critical_speed",
    "octave_distance",
    "flag_near_resonance",
]


def passage_frequency(speed: ArrayLike, length: ArrayLike) -> FloatArray:
    r"""Passage frequency of a repeated length, :math:`f = V/\ell` (§3.7 of [1]_).

    Parameters
    ----------
    speed : array_like
        Train speed :math:`V` [m/s].
    length : array_like
        Characteristic length :math:`\ell` [m].

    Returns
    -------
    numpy.ndarray or float
        Frequency [Hz].

    Examples
    --------
    Car passage in Fig. 3.13A of [1]_: 58.8 ft/s over 60 ft cars:

    >>> round(float(passage_frequency(58.8 * 0.3048, 60 * 0.3048)), 12)
    0.98
    """
    return cast(FloatArray, np.asarray(speed, dtype=float) / np.asarray(length, dtype=float))


def passage_frequencies(
    speed: ArrayLike, axle_spacing: ArrayLike, neighbouring_truck_distance: ArrayLike, car_length: ArrayLike
) -> dict[str, FloatArray]:
    r"""The three passage frequencies identified in Fig. 3.13 of [1]_.

    .. math::

        f_{wheel} = V/a, \quad f_{truck\,pair} = V/d_{nt}, \quad
        f_{car} = V/L_c

    Parameters
    ----------
    speed : array_like
        Train speed :math:`V` [m/s].
    axle_spacing : float
        :math:`a`, wheel-to-wheel (axle) distance within a truck [m].
    neighbouring_truck_distance : float
        :math:`d_{nt}`, distance between the neighbouring trucks of adjoining
        cars (Fig. 3.14) [m].
    car_length : float
        :math:`L_c` [m].

    Returns
    -------
    dict
        ``{"wheel": ..., "near_truck_pair": ..., "car": ...}`` [Hz].

    Examples
    --------
    Fig. 3.13A of [1]_ (58.8 ft/s; 6 ft 10 in, 15 ft, 60 ft):

    >>> ft = 0.3048
    >>> f = passage_frequencies(58.8 * ft, (6 + 10 / 12) * ft, 15 * ft, 60 * ft)
    >>> {k: round(float(v), 2) for k, v in f.items()}
    {'wheel': 8.6, 'near_truck_pair': 3.92, 'car': 0.98}
    """
    return {
        "wheel": passage_frequency(speed, axle_spacing),
        "near_truck_pair": passage_frequency(speed, neighbouring_truck_distance),
        "car": passage_frequency(speed, car_length),
    }


def critical_speed(frequency: ArrayLike, length: ArrayLike) -> FloatArray:
    r"""Speed at which the passage frequency of ``length`` equals ``frequency``.

    :math:`V = f\,\ell` (inverse of §3.7 of [1]_).

    Parameters
    ----------
    frequency : array_like
        Resonance frequency [Hz].
    length : array_like
        Characteristic length [m].

    Returns
    -------
    numpy.ndarray or float
        Speed [m/s].

    Examples
    --------
    >>> float(critical_speed(8.0, 2.5))
    20.0
    """
    return cast(FloatArray, np.asarray(frequency, dtype=float) * np.asarray(length, dtype=float))


def octave_distance(frequency: ArrayLike, reference: ArrayLike) -> FloatArray:
    r"""Distance between two frequencies in octaves, :math:`|\log_2(f/f_0)|`.

    Parameters
    ----------
    frequency : array_like
        [Hz].
    reference : array_like
        [Hz].

    Returns
    -------
    numpy.ndarray or float
        [octaves].

    Examples
    --------
    >>> float(octave_distance(20.0, 10.0))
    1.0
    """
    return cast(FloatArray, np.abs(np.log2(np.asarray(frequency, dtype=float) / np.asarray(reference, dtype=float))))


def flag_near_resonance(
    frequencies: FloatOrArray | dict[str, FloatOrArray],
    resonance: ArrayLike,
    octaves: float = 1.0 / 3.0,
    harmonics: int = 1,
) -> NDArray[np.bool_] | dict[str, bool]:
    r"""Which passage frequencies lie within a fraction of an octave of a resonance.

    A passage frequency :math:`f` (or one of its harmonics :math:`h f`,
    :math:`h = 1 \dots` ``harmonics``) is flagged if
    :math:`|\log_2(h f / f_0)| \le` ``octaves``. The default, one third of an
    octave either side, is the resolution of the one-third-octave spectra of
    Fig. 3.13 of [1]_. (To test "inside the 1/3-octave band centred on
    :math:`f_0`" use ``octaves=1/6``.)

    Parameters
    ----------
    frequencies : dict or array_like
        Passage frequencies [Hz], e.g. from :func:`passage_frequencies`.
    resonance : float
        :math:`f_0` [Hz], e.g. the slab or tie resonance.
    octaves : float, default 1/3
        Half-width of the window [octaves].
    harmonics : int, default 1
        Number of harmonics of each passage frequency to test (a train is a
        periodic load pattern, its passage spectrum has harmonics of the car
        passage frequency).

    Returns
    -------
    dict or numpy.ndarray
        For a dict input, ``{name: bool}``; otherwise a boolean array.

    Examples
    --------
    >>> flag_near_resonance({"wheel": 8.6, "car": 0.98}, 8.0)
    {'wheel': True, 'car': False}
    >>> flag_near_resonance({"car": 0.98}, 8.0, harmonics=8)
    {'car': True}
    """
    h = np.arange(1, int(harmonics) + 1)

    def _flag(f: FloatOrArray) -> NDArray[np.bool_]:
        fa = np.asarray(f, dtype=float)
        d = octave_distance(fa[..., None] * h, resonance)
        return cast(NDArray[np.bool_], np.any(d <= octaves, axis=-1))

    if isinstance(frequencies, dict):
        return {name: bool(_flag(f)) for name, f in frequencies.items()}
    return _flag(frequencies)
