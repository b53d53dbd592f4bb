"""On-disk format of the dataset: one compressed .npz shard per object state + manifest.json.

No pydrake, no torch. Every file is written to a temporary name in its own directory and
renamed into place (`os.replace`, atomic on POSIX), so a killed run leaves either a complete
shard or none (plus, at worst, a stray `*.tmp-*` file that the next run deletes).

Shards are byte-identical for identical contents: `numpy.savez_compressed` stamps each zip
member with the current time, so members are written here with a fixed timestamp and in a
fixed (sorted) order. See README.md for the keys.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path

import numpy as np

from aograsp_drake.atomic_io import atomic_write_bytes

FORMAT_VERSION = 1
MANIFEST_NAME = "manifest.json"
SHARD_DIR = "shards"
# The earliest time a zip header can hold: any fixed value makes the bytes reproducible.
_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)


def _atomic_write_bytes(path: Path, data: bytes) -> None:
    atomic_write_bytes(path, data)


def npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """A compressed .npz (readable by `np.load`) whose bytes depend only on `arrays`."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name in sorted(arrays):
            array = np.asarray(arrays[name])
            if array.dtype == object:
                raise TypeError(f"{name}: object arrays would need pickle; store strings as str arrays")
            member = io.BytesIO()
            # (np.ascontiguousarray would turn a 0-d array into 1-d.)
            contiguous = array if array.flags.c_contiguous else np.ascontiguousarray(array)
            np.lib.format.write_array(member, contiguous, allow_pickle=False)
            info = zipfile.ZipInfo(name + ".npy", date_time=_ZIP_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, member.getvalue(), compresslevel=6)
    return buffer.getvalue()


def write_npz_atomic(path: Path, arrays: dict[str, np.ndarray]) -> None:
    _atomic_write_bytes(Path(path), npz_bytes(arrays))


def write_json_atomic(path: Path, data) -> None:
    text = json.dumps(data, indent=1, sort_keys=True) + "\n"
    _atomic_write_bytes(Path(path), text.encode())


def read_shard(path: Path) -> dict[str, np.ndarray]:
    """All arrays of a shard (eagerly; the Dataset opens shards lazily itself)."""
    with np.load(path, allow_pickle=False) as data:
        return {name: data[name] for name in data.files}


def shard_info(arrays_or_npz) -> dict:
    """The shard's `info` JSON (instance, category, state, seeds, versions...)."""
    return json.loads(str(np.asarray(arrays_or_npz["info"]).reshape(-1)[0]))


def shard_path(root: Path, shard_name: str) -> Path:
    return Path(root) / SHARD_DIR / f"{shard_name}.npz"


def clean_temporaries(root: Path) -> int:
    """Deletes leftovers of writes that a kill interrupted; returns how many."""
    count = 0
    for directory in (Path(root), Path(root) / SHARD_DIR):
        if directory.is_dir():
            for tmp in directory.glob("*.tmp-*"):
                tmp.unlink(missing_ok=True)
                count += 1
    return count


def load_manifest(root: Path) -> dict | None:
    path = Path(root) / MANIFEST_NAME
    if not path.exists():
        return None
    return json.loads(path.read_text())


def ragged(offsets: np.ndarray, values: np.ndarray, i: int) -> np.ndarray:
    """Row i of a ragged array stored as (offsets (R+1,), flat values)."""
    return values[offsets[i] : offsets[i + 1]]


def pack_ragged(rows: list[np.ndarray], dtype, width: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(offsets (R+1,) int64, concatenated values) of a list of arrays."""
    lengths = [len(r) for r in rows]
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
    shape = (0,) if width is None else (0, width)
    values = (
        np.concatenate([np.asarray(r, dtype=dtype).reshape((-1,) + shape[1:]) for r in rows])
        if rows
        else np.zeros(shape, dtype)
    )
    return offsets, values.astype(dtype)
