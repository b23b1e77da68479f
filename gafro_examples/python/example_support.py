"""What the Python tutorials share: numbers, vectors, matrices and multivectors printed the same way.

Numbers have at most four decimals with trailing zeros dropped, and whatever rounds to zero prints as 0:
never as -0, nor as the 1e-17 that rounding leaves where an exact computation gives zero.
"""

import math

import numpy as np
import gafro


def number(x):
    """x with four decimals, trailing zeros dropped ("0.5", "-1.2346", "3", "0")."""
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    text = f"{0.0 if abs(x) < 5e-5 else x:.4f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def fmt(x):
    """A number as number(x); a vector as (x, y, z); a matrix one row per line, each indented by two spaces;
    a multivector as the sum of its nonzero terms ("1 e0 + 0.5 e1 - 2 ei")."""
    if hasattr(x, "bladeList"):
        return _multivector(x)
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return number(a)
    if a.ndim == 1 or 1 in a.shape:
        return "(" + ", ".join(number(v) for v in a.ravel()) + ")"
    lines = []
    for row in a:
        entries = [number(v) for v in row]
        lines.append("  " + "".join(" " * max(9 - len(e), 1) + e for e in entries))
    return "\n".join(lines)


def _multivector(x):
    """The nonzero terms of x, in the order of its blades."""
    terms = ""
    for blade, coefficient in zip(x.bladeList(), x.vector()):
        c = number(coefficient)
        if c == "0":
            continue
        negative = c.startswith("-")
        terms += ("-" if negative else "") if not terms else (" - " if negative else " + ")
        terms += c.lstrip("-") + ("" if blade == 0 else " " + gafro.bladeName(blade))
    return terms or "0"
