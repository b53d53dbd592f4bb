"""Atomic file writes: a killed job leaves either the old file or the complete new one.

Write to a temporary file in the target's folder, fsync, then `os.replace` (atomic on POSIX).
No pydrake here.
"""

import contextlib
import os
import tempfile
from pathlib import Path


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """`with atomic_output(p) as stream: ...` writes p only if the block completes."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as stream:
            yield stream
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(tmp_name, 0o644)  # mkstemp makes it private; these are ordinary shared files
        os.replace(tmp_name, path)
    except BaseException:
        Path(tmp_name).unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    with atomic_output(path) as stream:
        stream.write(data)


class OutputPathError(ValueError):
    """An output path that cannot be written; the message is one line."""


def check_writable(path: str | os.PathLike, what: str = "output") -> None:
    """Raises OutputPathError unless `path` can be written (creating its missing folders), so
    that a command refuses a bad output path before its work, not after."""
    path = Path(path)
    if path.is_dir():
        raise OutputPathError(f"{what} {path}: is a directory, expected a file path")
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputPathError(f"{what} {path}: not writable")
    check_writable_dir(path.parent, what, label=str(path))


def check_writable_dir(directory: str | os.PathLike, what: str = "output", label: str | None = None) -> None:
    """Raises OutputPathError unless `directory` is, or can be made as, a writable folder."""
    directory = Path(os.path.abspath(directory))
    label = label or str(directory)
    existing = directory
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise OutputPathError(f"{what} {label}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise OutputPathError(f"{what} {label}: folder {existing} is not writable")
    # os.access says yes to root even where nothing can be made (read-only mounts, /proc); an
    # anonymous temporary file (nothing is left behind) does not lie.
    try:
        tempfile.TemporaryFile(dir=existing).close()
    except OSError as e:
        raise OutputPathError(f"{what} {label}: cannot write in {existing}: {e.strerror}") from None
