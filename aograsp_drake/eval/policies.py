"""What an evaluation compares: policies by name, the network one once per checkpoint.

`--policies aograsp,rigid,random --checkpoint A.pt --checkpoint runs/b/` evaluates rigid,
random and one `aograsp` per checkpoint, each with a report label (`aograsp` for the shipped
weights, `aograsp:<name>` for others, the name taken from the file or its run directory).
Each spec carries the checkpoint's content hash, so a finished result is reused only for the
very same weights. No pydrake, no torch.
"""

from __future__ import annotations

import dataclasses as dc
import hashlib
from pathlib import Path

from aograsp_drake.vocabulary import ORACLE, POLICIES, Policy


class PolicyError(ValueError):
    """A policy list or checkpoint that cannot be evaluated (the message says which)."""


@dc.dataclass(frozen=True)
class PolicySpec:
    name: str  # one of POLICIES
    label: str  # unique within an evaluation; names the policy in every table
    checkpoint: str = ""  # aograsp: the weights file ("" = the shipped ones)
    checkpoint_sha256: str = ""

    def to_dict(self) -> dict:
        return dc.asdict(self)


def _file_sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _checkpoint_file(path: str) -> Path:
    """A checkpoint file, or a training run directory (its best.pt)."""
    candidate = Path(path)
    if candidate.is_dir():
        candidate = candidate / "best.pt"
    if not candidate.is_file():
        raise PolicyError(f"--checkpoint {path}: no such checkpoint file")
    return candidate


def _checkpoint_label(path: Path) -> str:
    """`aograsp` for the shipped weights, else `aograsp:<file stem>`, or `aograsp:<run directory>`
    for a run's best.pt / last.pt / pointscore.pt (a recipe run's result)."""
    from aograsp_drake.learning.scorer import SHIPPED_CHECKPOINT

    if SHIPPED_CHECKPOINT.is_file() and path.resolve() == SHIPPED_CHECKPOINT.resolve():
        return Policy.AOGRASP.value
    return f"{Policy.AOGRASP}:" + (
        path.parent.name if path.stem in ("best", "last", "pointscore") else path.stem
    )


def parse_policies(
    policies: str | list[str], checkpoints: list[str] | None = None, allow_oracle: bool = False
) -> list[PolicySpec]:
    """Specs for a comma-separated policy list and any number of checkpoints (each one an
    `aograsp` entry; `aograsp` without checkpoints means the shipped weights). `oracle` only
    where `allow_oracle` (the sim protocol)."""
    from aograsp_drake.learning.scorer import resolve_checkpoint  # (no torch import at module level)

    names = [n.strip() for n in (policies.split(",") if isinstance(policies, str) else policies) if n.strip()]
    known = (*POLICIES, ORACLE) if allow_oracle else POLICIES
    unknown = [n for n in names if n not in known]
    if unknown:
        raise PolicyError(f"--policies: unknown {', '.join(unknown)}; choose from {', '.join(known)}")
    checkpoints = list(checkpoints or [])
    if checkpoints and Policy.AOGRASP not in names:
        names.insert(0, Policy.AOGRASP.value)
    specs = []
    for name in dict.fromkeys(names):  # in order, once each
        if name != Policy.AOGRASP:
            specs.append(PolicySpec(name, name))
            continue
        if not checkpoints:
            try:
                shipped = resolve_checkpoint(None)
            except ValueError as e:
                raise PolicyError(" ".join(str(e).split())) from None
            specs.append(PolicySpec(name, name, str(shipped), _file_sha256(shipped)))
            continue
        for path in checkpoints:
            file = _checkpoint_file(path)
            specs.append(PolicySpec(name, _checkpoint_label(file), str(file), _file_sha256(file)))
    labels = [s.label for s in specs]
    duplicated = sorted({label for label in labels if labels.count(label) > 1})
    if duplicated:
        raise PolicyError(f"two checkpoints would both be reported as {', '.join(duplicated)}; rename one")
    return specs


def check_checkpoints_load(specs: list[PolicySpec]) -> None:
    """Loads every checkpoint once here, so that an incompatible file is one clear error before
    any worker starts (rather than a traceback from inside a job)."""
    from aograsp_drake.learning.checkpoint import load_pointscore_checkpoint

    for spec in specs:
        if spec.name == Policy.AOGRASP:
            try:
                load_pointscore_checkpoint(spec.checkpoint, map_location="cpu")
            except ValueError as e:  # CheckpointError
                raise PolicyError(f"{spec.label}: {' '.join(str(e).split())}") from None
