"""Binomial success rates with 95 % Wilson score intervals (pure)."""

from __future__ import annotations

import math

Z_95 = 1.959963984540054


def wilson_interval(successes: int, n: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson score interval of a success probability from `successes` out of `n` trials.

    Unlike the normal approximation it stays inside [0, 1] and is informative at 0/n and n/n,
    which small benchmark cells often are. n = 0 gives (0, 1): nothing is known.
    """
    if n < 0 or not 0 <= successes <= n:
        raise ValueError(f"need 0 <= successes <= n, got {successes}/{n}")
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def rate_cell(successes: int, n: int) -> str:
    """'45.0 [38.1, 52.1] (45/100)' in percent; '–' for an empty cell."""
    if n == 0:
        return "–"
    lo, hi = wilson_interval(successes, n)
    return f"{100 * successes / n:.1f} [{100 * lo:.1f}, {100 * hi:.1f}] ({successes}/{n})"
