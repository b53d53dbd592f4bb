"""Load and save point-score checkpoints: the authors' published file and our own.

Two layouts are read, both with `torch.load(weights_only=True)` (no arbitrary unpickling):

- **reference**: the authors' plain state dict (`770-network.pth`: 268 tensors, of which the
  132 `siamese_pointnet.*` training-only entries are dropped, as the authors' loader drops every
  key containing "siamese"), optionally with a sibling `conf.pth` (a pickled argparse.Namespace)
  whose `pn_radius`, `pn_nsample`, `feat_dim`, `dropout_p` configure the model;
- **ours**: the same 136 tensors plus one extra entry, `METADATA_KEY`, a uint8 tensor holding
  UTF-8 JSON `{"format", "format_version", "hyperparameters", "user"}`. Keeping the record inside
  the state dict as a tensor keeps the file a plain weights-only state dict, and the metadata can
  never be separated from the weights. The authors' loader rejects that one unexpected key: for
  them, delete it first, or save with `metadata=None`, which writes exactly the 136 reference
  tensors.

Every failure (missing file, non-torch or corrupt file, missing / unexpected keys, wrong
shapes or dtypes, non-finite values, incompatible conf) raises `CheckpointError`.
"""

import argparse
import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path

import torch

from aograsp_drake.atomic_io import atomic_output
from aograsp_drake.learning.pointscore_net import (
    DEFAULT_DROPOUT,
    DEFAULT_NSAMPLES,
    DEFAULT_RADII,
    FEATURE_DIM,
    PointScoreNet,
)

METADATA_KEY = "__aograsp_drake_metadata__"
FORMAT_NAME = "aograsp_drake.pointscore"
FORMAT_VERSION = 1
REFERENCE_CONF_NAME = "conf.pth"
_SHOWN_KEYS = 5  # how many offending keys an error message lists


class CheckpointError(ValueError):
    """A checkpoint file that cannot be loaded as a point-score model; the message says why."""


def _key_list(keys: Iterable[str]) -> str:
    keys = sorted(keys)
    shown = ", ".join(keys[:_SHOWN_KEYS])
    more = f", ... ({len(keys)} in all)" if len(keys) > _SHOWN_KEYS else f" ({len(keys)})"
    return shown + more


def _load_error_detail(error: Exception) -> str:
    """The informative line of a torch.load error (whose text ends in generic advice)."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    detail = next((line for line in reversed(lines) if "documentation" not in line), "")
    return f"{type(error).__name__}: {detail}"[:300]


def _torch_load(path: Path, map_location, what: str = "checkpoint") -> object:
    if not path.is_file():
        raise CheckpointError(f"{what} file not found: {path}")
    try:
        return torch.load(path, map_location=map_location, weights_only=True)
    except Exception as error:  # torch raises several unrelated types for unreadable files
        raise CheckpointError(
            f"{path} is not a readable {what}: corrupt, truncated, or not a weights-only torch file "
            f"({_load_error_detail(error)})"
        ) from error


def _decode_metadata(path: Path, blob: object) -> dict:
    if not isinstance(blob, torch.Tensor) or blob.dtype != torch.uint8 or blob.ndim != 1:
        raise CheckpointError(f"{path}: entry {METADATA_KEY!r} must be a 1-D uint8 tensor of UTF-8 JSON")
    try:
        record = json.loads(blob.cpu().numpy().tobytes().decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise CheckpointError(f"{path}: entry {METADATA_KEY!r} is not valid UTF-8 JSON: {error}") from error
    if not isinstance(record, dict) or record.get("format") != FORMAT_NAME:
        raise CheckpointError(f"{path}: metadata record is not an {FORMAT_NAME!r} record")
    if record.get("format_version") != FORMAT_VERSION:
        raise CheckpointError(
            f"{path}: metadata format_version {record.get('format_version')!r} is not supported "
            f"(this code reads version {FORMAT_VERSION})"
        )
    return record


def _load_reference_conf(conf_path: Path) -> dict:
    """The fields of the authors' conf.pth that matter here, as plain Python values."""
    with torch.serialization.safe_globals([argparse.Namespace]):
        conf = _torch_load(conf_path, "cpu", what="conf.pth")
    if not isinstance(conf, argparse.Namespace):
        raise CheckpointError(
            f"{conf_path}: expected a pickled argparse.Namespace, got {type(conf).__name__}"
        )
    fields = ("pn_radius", "pn_nsample", "feat_dim", "dropout_p", "npoint", "frame")
    return {name: getattr(conf, name) for name in fields if hasattr(conf, name)}


def _model_from_hyperparameters(source: Path, hyperparameters: Mapping) -> PointScoreNet:
    """Build the model an on-disk record asks for, or explain why it is incompatible."""
    feat_dim = hyperparameters.get("feat_dim", FEATURE_DIM)
    if feat_dim != FEATURE_DIM:
        raise CheckpointError(
            f"{source}: feat_dim {feat_dim!r} is not supported (the network has {FEATURE_DIM})"
        )
    radii = hyperparameters.get("pn_radius", DEFAULT_RADII)
    nsamples = hyperparameters.get("pn_nsample", DEFAULT_NSAMPLES)
    dropout_p = hyperparameters.get("dropout_p", DEFAULT_DROPOUT)
    try:
        radii = [float(r) for r in radii]
        nsamples = [int(k) for k in nsamples]
        ok = len(radii) == len(nsamples) == 4 and all(r > 0 for r in radii) and all(k > 0 for k in nsamples)
        ok = ok and 0.0 <= float(dropout_p) < 1.0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise CheckpointError(
            f"{source}: incompatible hyperparameters pn_radius={radii!r}, pn_nsample={nsamples!r}, "
            f"dropout_p={dropout_p!r} (need 4 positive radii, 4 positive neighbour counts, 0 <= dropout_p < 1)"
        )
    return PointScoreNet(radii=radii, nsamples=nsamples, dropout_p=float(dropout_p))


def _check_state_dict(path: Path, state: Mapping[str, torch.Tensor], model: PointScoreNet) -> None:
    expected = model.state_dict()
    missing = expected.keys() - state.keys()
    unexpected = state.keys() - expected.keys()
    problems = []
    if missing:
        problems.append(f"missing keys: {_key_list(missing)}")
    if unexpected:
        problems.append(f"unexpected keys: {_key_list(unexpected)}")
    common = [key for key in expected if key in state]
    wrong_shape = [key for key in common if state[key].shape != expected[key].shape]
    if wrong_shape:
        details = "; ".join(
            f"{key}: expected {tuple(expected[key].shape)}, got {tuple(state[key].shape)}"
            for key in wrong_shape[:_SHOWN_KEYS]
        )
        problems.append(f"wrong shapes in {len(wrong_shape)} keys: {details}")
    wrong_kind = [
        key for key in common if state[key].is_floating_point() != expected[key].is_floating_point()
    ]
    if wrong_kind:
        problems.append(f"wrong dtype (float vs integer) in keys: {_key_list(wrong_kind)}")
    non_finite = [
        key
        for key in common
        if key not in wrong_kind and state[key].is_floating_point() and not torch.isfinite(state[key]).all()
    ]
    if non_finite:
        problems.append(f"non-finite values in keys: {_key_list(non_finite)}")
    if problems:
        raise CheckpointError(f"{path} does not match the point-score network: " + "; ".join(problems))


def load_pointscore_checkpoint(
    path: str | os.PathLike,
    map_location: str | torch.device = "cpu",
    conf_path: str | os.PathLike | None = None,
) -> tuple[PointScoreNet, dict]:
    """Load a reference or aograsp_drake checkpoint into a `PointScoreNet` (in eval mode).

    conf_path: the authors' conf.pth for a reference file; by default a `conf.pth` beside the
    checkpoint is used when present (ignored for our format, which carries its own record).

    Returns (model, metadata), metadata = {"checkpoint_format": "aograsp_drake" or "reference",
    "hyperparameters": model.hyperparameters, "user": the dict given to
    `save_pointscore_checkpoint` (ours) or None, "conf": the relevant conf.pth fields
    (reference with conf) or None}.
    """
    path = Path(path)
    state = _torch_load(path, map_location)
    if not isinstance(state, Mapping) or not all(isinstance(key, str) for key in state):
        raise CheckpointError(f"{path} does not hold a state dict (got {type(state).__name__})")
    not_tensors = [
        key for key, value in state.items() if key != METADATA_KEY and not isinstance(value, torch.Tensor)
    ]
    if not_tensors:
        raise CheckpointError(f"{path}: entries that are not tensors: {_key_list(not_tensors)}")
    state = {key: value for key, value in state.items() if "siamese" not in key}
    conf = record = None
    if METADATA_KEY in state:
        record = _decode_metadata(path, state.pop(METADATA_KEY))
        model = _model_from_hyperparameters(path, record.get("hyperparameters", {}))
    else:
        conf_file = Path(conf_path) if conf_path is not None else path.with_name(REFERENCE_CONF_NAME)
        if conf_path is not None or conf_file.is_file():
            conf = _load_reference_conf(conf_file)
        model = _model_from_hyperparameters(conf_file if conf else path, conf or {})
    _check_state_dict(path, state, model)
    try:
        model.load_state_dict(state, strict=True)
    except RuntimeError as error:
        raise CheckpointError(f"{path}: {error}") from error
    devices = {tensor.device for tensor in state.values()}
    if len(devices) == 1:
        model.to(devices.pop())
    metadata = {
        "checkpoint_format": "aograsp_drake" if record is not None else "reference",
        "hyperparameters": model.hyperparameters,
        "user": record.get("user") if record is not None else None,
        "conf": conf,
    }
    return model.eval(), metadata


def save_pointscore_checkpoint(
    model: PointScoreNet, path: str | os.PathLike, metadata: dict | None = None
) -> None:
    """Write model's weights (and a JSON-serialisable metadata dict) to path, atomically.

    With metadata=None the file is exactly the 136-tensor reference state dict, loadable by the
    authors' code unchanged. The file appears complete or not at all: it is written to a
    temporary file in the same folder, flushed to disk and renamed over path.
    """
    path = Path(path)
    state = {key: value.detach().cpu() for key, value in model.state_dict().items()}
    if metadata is not None:
        record = {
            "format": FORMAT_NAME,
            "format_version": FORMAT_VERSION,
            "hyperparameters": model.hyperparameters,
            "user": metadata,
        }
        try:
            encoded = json.dumps(record, sort_keys=True, allow_nan=False).encode("utf-8")
        except (TypeError, ValueError) as error:
            raise CheckpointError(f"metadata for {path} is not JSON-serialisable: {error}") from error
        state[METADATA_KEY] = torch.frombuffer(bytearray(encoded), dtype=torch.uint8)
    with atomic_output(path) as stream:
        torch.save(state, stream)
