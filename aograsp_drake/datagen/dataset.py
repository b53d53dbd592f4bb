"""A lazy PyTorch Dataset over a generated dataset directory (manifest.json + shards).

    ds = AOGraspDataset("data/aograsp_v1", split="train", mode="finetune")
    ds[0] -> {"points": (4096, 3) float32 camera frame, "heatmap": (4096,) float32,
              "binary": (4096,) float32, "instance": str, "category": str, "state": "closed"|"open"}
    AOGraspDataset(root, split="train", mode="pretrain")[0]
          -> {"points_a": (4096, 3), "points_b": (4096, 3), "matches": (K, 2) int64 indices into a / b}

The index is built from the manifest alone (no shard is opened until an item is read); each
worker keeps the arrays it last decompressed for a few shards, so items of one shard read in
sequence decompress it once.
"""

from __future__ import annotations

import collections
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from aograsp_drake.datagen.storage import load_manifest

MODES = ("finetune", "pretrain")
_CACHED_SHARDS = 4


class AOGraspDataset(Dataset):
    def __init__(self, root, split: str = "train", mode: str = "finetune", as_tensors: bool = False):
        """`as_tensors`: return torch tensors instead of numpy arrays (strings stay str)."""
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        self.root = Path(root)
        manifest = load_manifest(self.root)
        if manifest is None:
            raise FileNotFoundError(f"no manifest.json in {self.root}")
        self.split, self.mode, self.as_tensors = split, mode, as_tensors
        self.shards = [s for s in manifest["shards"] if s["split"] == split]
        # (shard number, cloud or pair number) per item.
        counts = [s["clouds"] if mode == "finetune" else s["pairs"] for s in self.shards]
        self._items = np.array(
            [(i, j) for i, n in enumerate(counts) for j in range(n)], dtype=np.int64
        ).reshape(-1, 2)
        self._cache: collections.OrderedDict = collections.OrderedDict()

    def __len__(self) -> int:
        return len(self._items)

    def item_labels(self, key: str) -> list:
        """A per-shard label of every item, from the manifest alone (no shard read): key
        "state" ("closed"/"open"), "category", "instance", or "positives" (the number of
        successful grasp trials of the item's object state, an int)."""
        if key not in ("state", "category", "instance", "positives"):
            raise ValueError(f"key must be state, category, instance or positives, got {key!r}")
        return [self.shards[shard_number][key] for shard_number in self._items[:, 0]]

    def _array(self, shard_number: int, name: str) -> np.ndarray:
        key = (shard_number, name)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        with np.load(self.root / self.shards[shard_number]["file"], allow_pickle=False) as data:
            array = data[name]
        self._cache[key] = array
        while len(self._cache) > _CACHED_SHARDS * 5:
            self._cache.popitem(last=False)
        return array

    def _convert(self, item: dict) -> dict:
        if not self.as_tensors:
            return item
        return {k: torch.from_numpy(v) if isinstance(v, np.ndarray) else v for k, v in item.items()}

    def __getitem__(self, index: int) -> dict:
        if not -len(self) <= index < len(self):
            raise IndexError(index)
        shard_number, j = (int(x) for x in self._items[index])
        shard = self.shards[shard_number]
        if self.mode == "finetune":
            return self._convert(
                dict(
                    points=np.array(self._array(shard_number, "points_C")[j], dtype=np.float32),
                    heatmap=np.array(self._array(shard_number, "heatmap")[j], dtype=np.float32),
                    binary=np.array(self._array(shard_number, "binary")[j], dtype=np.float32),
                    instance=shard["instance"],
                    category=shard["category"],
                    state=shard["state"],
                )
            )
        a, b = (int(x) for x in self._array(shard_number, "pairs")[j])
        offsets = self._array(shard_number, "match_offsets")
        matches = self._array(shard_number, "matches")[offsets[j] : offsets[j + 1]].astype(np.int64)
        points = self._array(shard_number, "points_C")
        return self._convert(
            dict(
                points_a=np.array(points[a], dtype=np.float32),
                points_b=np.array(points[b], dtype=np.float32),
                matches=matches,
            )
        )
