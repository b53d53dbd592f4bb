"""Seeded parameter sampling with overrides, and the shared colour palette."""

from __future__ import annotations

import functools
import zlib
from pathlib import Path

import numpy as np

from aograsp_drake.objects.files import hash_files
from aograsp_drake.objects.parts import HandleDesign

GENERATOR_VERSION = "1"


def source_digest(folder: Path) -> str:
    """A short hash of every Python source file in `folder` (names and bytes)."""
    return hash_files(Path(folder).glob("*.py"))


@functools.cache
def generator_cache_key() -> str:
    """The folder name generated objects are cached under: `GENERATOR_VERSION` (which also
    seeds the draws, so bumping it changes every object) and a digest of this package's code,
    so an edit to the code that writes objects is never served files an older one wrote."""
    return f"{GENERATOR_VERSION}-{source_digest(Path(__file__).parent)}"


def rng_for(category: str, seed: int) -> np.random.Generator:
    """The generator's random stream: fixed by (category, seed, GENERATOR_VERSION)."""
    key = [zlib.crc32(category.encode()), int(seed), zlib.crc32(GENERATOR_VERSION.encode())]
    return np.random.default_rng(np.random.SeedSequence(key))


class Params:
    """Draws named parameters; an override replaces the drawn value of the same name.

    Every call draws from the stream whether or not it is overridden, so overriding one
    parameter leaves all the others as they were for that seed.
    """

    def __init__(self, rng: np.random.Generator, overrides: dict):
        self.rng = rng
        self.overrides = dict(overrides)
        self.values: dict = {}

    def _take(self, name, drawn):
        value = self.overrides.get(name, drawn)
        self.values[name] = value
        return value

    def uniform(self, name, lo, hi, digits=4) -> float:
        return self._take(name, round(float(self.rng.uniform(lo, hi)), digits))

    def choice(self, name, options, p=None):
        index = int(self.rng.choice(len(options), p=p))
        return self._take(name, options[index])

    def integer(self, name, lo, hi) -> int:
        """Uniform integer in [lo, hi] (both included)."""
        return self._take(name, int(self.rng.integers(lo, hi + 1)))

    def flag(self, name, probability) -> bool:
        return self._take(name, bool(self.rng.uniform() < probability))

    def seed(self, name) -> int:
        return self._take(name, int(self.rng.integers(0, 2**31 - 1)))

    def child(self, name) -> Params:
        """A sub-stream (for the details of one choice) that shares names and overrides, so
        the number of draws a choice makes never shifts the draws after it."""
        sub = Params(np.random.default_rng(self.seed(f"{name}_stream")), {})
        sub.overrides, sub.values = self.overrides, self.values
        return sub

    def finish(self):
        unknown = sorted(set(self.overrides) - set(self.values))
        if unknown:
            raise ValueError(f"unknown parameters {unknown}; known: {sorted(self.values)}")


# Colours (linear-ish RGB in [0, 1], alpha 1).
WOODS = [(0.76, 0.60, 0.42), (0.55, 0.38, 0.24), (0.86, 0.76, 0.60), (0.42, 0.29, 0.19), (0.68, 0.50, 0.33)]
PAINTS = [
    (0.94, 0.94, 0.92),
    (0.97, 0.96, 0.93),
    (0.55, 0.58, 0.60),
    (0.30, 0.32, 0.35),
    (0.62, 0.70, 0.66),
    (0.20, 0.27, 0.38),
    (0.80, 0.78, 0.72),
]
APPLIANCE = {
    "white": (0.93, 0.93, 0.93),
    "black": (0.10, 0.10, 0.11),
    "steel": (0.70, 0.71, 0.73),
    "silver": (0.80, 0.81, 0.83),
}
HANDLE_COLOURS = [(0.78, 0.78, 0.80), (0.12, 0.12, 0.13), (0.70, 0.57, 0.32), (0.55, 0.56, 0.58)]
HOLD_COLOURS = [
    (0.90, 0.45, 0.10),
    (0.20, 0.55, 0.85),
    (0.85, 0.20, 0.30),
    (0.95, 0.85, 0.20),
    (0.30, 0.70, 0.35),
]
GLASS = (0.05, 0.06, 0.08, 1.0)
DARK = (0.12, 0.12, 0.13, 1.0)
CARDBOARD = (0.72, 0.55, 0.36, 1.0)


def rgba(rgb) -> tuple:
    return (float(rgb[0]), float(rgb[1]), float(rgb[2]), 1.0)


def pick_colour(P: Params, name, palette) -> tuple:
    index = P.integer(name, 0, len(palette) - 1)
    return rgba(palette[index])


# Handle dimensions by style: (length, radius, clearance, width) ranges. "Hard" styles
# (safes) have shallow clearances on purpose.
_HANDLE_RANGES = {
    "bar": dict(length=(0.10, 0.32), radius=(0.005, 0.008), clearance=(0.028, 0.045)),
    "bar_square": dict(length=(0.10, 0.32), radius=(0.005, 0.008), clearance=(0.028, 0.042)),
    "lshaped": dict(
        length=(0.09, 0.14), radius=(0.005, 0.007), clearance=(0.028, 0.04), width=(0.018, 0.026)
    ),
    "knob": dict(head_radius=(0.014, 0.021), radius=(0.007, 0.011), clearance=(0.026, 0.034)),
    "recessed": dict(
        length=(0.09, 0.18), radius=(0.005, 0.006), clearance=(0.026, 0.032), width=(0.052, 0.065)
    ),
    "hold_smooth": dict(length=(0.075, 0.10), width=(0.05, 0.065), clearance=(0.035, 0.05)),
    "hold_textured": dict(length=(0.075, 0.10), width=(0.05, 0.065), clearance=(0.035, 0.05)),
    "tab": dict(length=(0.04, 0.08), radius=(0.0025, 0.004), clearance=(0.03, 0.045)),
}
_HARD_HANDLE_RANGES = {
    "knob": dict(head_radius=(0.014, 0.02), radius=(0.006, 0.01), clearance=(0.010, 0.018)),
    "lshaped": dict(
        length=(0.08, 0.13), radius=(0.006, 0.008), clearance=(0.014, 0.022), width=(0.018, 0.024)
    ),
    "bar": dict(length=(0.07, 0.12), radius=(0.006, 0.008), clearance=(0.014, 0.02)),
    "wheel": dict(head_radius=(0.05, 0.075), radius=(0.005, 0.007), clearance=(0.012, 0.02)),
}


def sample_handle(
    P: Params, prefix: str, types, p=None, max_length=None, hard=False, colours=HANDLE_COLOURS
) -> HandleDesign | None:
    """A handle design named `prefix` ("none" gives None)."""
    kind = P.choice(f"{prefix}_type", list(types), p=p)
    P = P.child(prefix)
    if kind == "none":
        return None
    table = _HARD_HANDLE_RANGES if hard else _HANDLE_RANGES
    if kind not in table:  # Only an override can name one (the drawn types are in the table).
        raise ValueError(
            f"{prefix}_type {kind!r} is not a handle style here; one of {sorted(table)} or 'none'"
        )
    ranges = table[kind]
    dims = {key: P.uniform(f"{prefix}_{key}", *bounds) for key, bounds in ranges.items()}
    if max_length is not None and "length" in dims:
        dims["length"] = round(min(dims["length"], max_length), 4)
    palette = HOLD_COLOURS if kind.startswith("hold") else colours
    colour = pick_colour(P, f"{prefix}_colour", palette)
    return HandleDesign(type=kind, rgba=colour, seed=P.seed(f"{prefix}_shape_seed"), **dims)
