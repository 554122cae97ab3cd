"""Number formatting for templates (presentation only)."""

from __future__ import annotations

import math


def num(x, sig: int = 4) -> str:
    """Significant-figure formatting without exponent for ordinary magnitudes.

    >>> num(62.8318), num(0.000123456), num(1.0e9)
    ('62.83', '0.0001235', '1e+09')
    """
    if x is None:
        return "–"
    x = float(x)
    if not math.isfinite(x):
        return "∞" if x > 0 else ("−∞" if x < 0 else "–")
    return f"{x:.{sig}g}".replace("-", "−")


def sci(x, sig: int = 4) -> str:
    """Always-scientific formatting, e.g. '4.215e+06'."""
    return f"{float(x):.{sig - 1}e}"


def db(x) -> str:
    """Level in dB with one decimal and a real minus sign.

    >>> db(-9.5037)
    '−9.5'
    """
    if x is None or not math.isfinite(float(x)):
        return "–"
    return f"{float(x):.1f}".replace("-", "−")


def hz(x) -> str:
    """Frequency with 3-4 significant figures, e.g. '9.995'."""
    return num(x, 4)


def passfail(ok) -> str:
    return "PASS" if ok else "FAIL"


def qty(text, sig: int = 4) -> str:
    """A quantity text such as '12.619146889603869 Hz' with its number to ``sig`` figures.

    >>> qty("12.619146889603869 Hz"), qty(0.48672976391208467), qty("n/a")
    ('12.62 Hz', '0.4867', 'n/a')
    """
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return num(text, sig)
    head, _, tail = str(text).partition(" ")
    try:
        value = float(head)
    except ValueError:
        return str(text)
    return (num(value, sig) + (" " + tail if tail else "")).strip()


def csv_name(name: str) -> str:
    """A CSV header or text cell, quoted only when it holds a comma or a quote.

    >>> print(csv_name("f_hz"), csv_name("a,b"))
    f_hz "a,b"
    """
    return '"' + name.replace('"', '""') + '"' if ("," in name or '"' in name) else name


def csv_number(x) -> str:
    """A CSV number cell: full precision (``repr``), '' for None, 'nan'/'inf'/'-inf'.

    >>> csv_number(0.1), csv_number(None), csv_number(float("-inf"))
    ('0.1', '', '-inf')
    """
    if x is None:
        return ""
    x = float(x)
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return repr(x)


def csv_table(header: list[str], rows: list[list]) -> str:
    """CSV text of a table: text cells through :func:`csv_name`, numbers through :func:`csv_number`."""

    def cell(v) -> str:
        return csv_name(v) if isinstance(v, str) else csv_number(v)

    return "\n".join([",".join(csv_name(h) for h in header)] + [",".join(cell(v) for v in row) for row in rows]) + "\n"
