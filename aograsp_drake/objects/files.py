"""An object's files on disk, their content hash, and writing a directory of them atomically.
No other imports from the objects package: the library and the bring-your-own loaders both
build on this."""

from __future__ import annotations

import hashlib
import os
import shutil
import uuid
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class ObjectFiles:
    """A resolved articulated object: its model file, its metadata (schema in README.md)."""

    name: str
    model_path: Path  # SDFormat (or URDF for brought-in objects)
    metadata_path: Path
    metadata: dict


def hash_files(paths) -> str:
    """A short hash of the files' names and bytes, in sorted order: a cache key for what is
    derived from them."""
    digest = hashlib.sha256()
    for path in sorted(paths):
        digest.update(str(path.name).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def write_directory_atomically(final: Path, write: Callable[[Path], None], done: Callable[[], bool]) -> None:
    """Unless `done()`, runs `write(tmp)` into a temporary sibling of `final` and renames it into
    place, so concurrent processes never see half-written files. The first writer wins: a
    process that loses the race drops its copy (generators are deterministic, so the files
    are the same); an empty `final` (e.g. made by `paths.cache_dir`) is not a result."""
    if done():
        return
    tmp = final.parent / f".{final.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir(parents=True)
    try:
        write(tmp)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    try:
        if final.exists() and not any(final.iterdir()):
            final.rmdir()
        os.rename(tmp, final)
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        if not done():
            raise
