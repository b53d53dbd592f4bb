"""The paper's splits: which categories and which instance seeds each split uses (pure).

Train categories (Box, Dishwasher, Microwave, Safe, TrashCan): most instances `train`, some
held out as `val`; test categories (Oven, StorageFurniture): `test` only. Each split draws
instance seeds from its own range, so a held-out instance can never be a training one.
"""

from __future__ import annotations

TRAIN_CATEGORIES = ("Box", "Dishwasher", "Microwave", "Safe", "TrashCan")
TEST_CATEGORIES = ("Oven", "StorageFurniture")
SPLITS = ("train", "val", "test")
# The splits nothing trains on: held-out train-category instances, then the test categories.
HELD_OUT_SPLITS = ("val", "test")
SPLIT_CATEGORIES = {"train": TRAIN_CATEGORIES, "val": TRAIN_CATEGORIES, "test": TEST_CATEGORIES}
# Disjoint instance-seed ranges per split: [start, start + SEED_RANGE).
SEED_RANGE = 100_000
SPLIT_SEED_START = {"train": 0, "val": 100_000, "test": 200_000}


def instance_seeds(split: str, count: int, first: int = 0) -> list[int]:
    """Seeds of instances first .. first + count - 1 of a split (within its own range)."""
    if split not in SPLITS:
        raise ValueError(f"split must be one of {SPLITS}, got {split!r}")
    if first < 0 or first + count > SEED_RANGE:
        raise ValueError(f"instances {first}..{first + count - 1} leave the split's seed range")
    start = SPLIT_SEED_START[split]
    return list(range(start + first, start + first + count))


def split_of_seed(seed: int) -> str:
    for split, start in SPLIT_SEED_START.items():
        if start <= seed < start + SEED_RANGE:
            return split
    raise ValueError(f"seed {seed} is in no split's range")


def check_categories(split: str, categories) -> None:
    """Refuses a category that the split must not contain (e.g. Oven in train)."""
    allowed = SPLIT_CATEGORIES[split]
    bad = [c for c in categories if c not in allowed]
    if bad:
        raise ValueError(f"split {split!r} takes only {', '.join(allowed)}; not {', '.join(bad)}")
