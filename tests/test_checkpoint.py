"""Checkpoint loading/saving: the published key layout (written out from the spec, not from the
model), our metadata format, and one clear error type for every kind of bad file."""

import argparse
import os
from collections import OrderedDict
from pathlib import Path

import numpy as np
import pytest
import torch

from aograsp_drake.learning.checkpoint import (
    METADATA_KEY,
    CheckpointError,
    load_pointscore_checkpoint,
    save_pointscore_checkpoint,
)
from aograsp_drake.learning.pointscore_net import PointScoreNet

pytestmark = pytest.mark.usefixtures("single_torch_thread")


# (in, out) channels of each Conv → BN → ReLU layer, from the tables of
# ../shared/aograsp_checkpoint_format.md. Layer i has its conv at index 3i and its BN at 3i + 1.
SPEC_SHARED_MLPS = {
    "pointnet2.SA_modules.0.mlps.0": [(6, 32), (32, 32), (32, 64)],
    "pointnet2.SA_modules.1.mlps.0": [(67, 64), (64, 64), (64, 128)],
    "pointnet2.SA_modules.2.mlps.0": [(131, 128), (128, 128), (128, 256)],
    "pointnet2.SA_modules.3.mlps.0": [(259, 256), (256, 256), (256, 512)],
    "pointnet2.FP_modules.0.mlp": [(131, 128), (128, 128), (128, 128)],
    "pointnet2.FP_modules.1.mlp": [(320, 256), (256, 128)],
    "pointnet2.FP_modules.2.mlp": [(384, 256), (256, 256)],
    "pointnet2.FP_modules.3.mlp": [(768, 256), (256, 256)],
}


def batch_norm_keys(prefix: str, channels: int) -> dict[str, tuple[int, ...]]:
    return {
        f"{prefix}.weight": (channels,),
        f"{prefix}.bias": (channels,),
        f"{prefix}.running_mean": (channels,),
        f"{prefix}.running_var": (channels,),
        f"{prefix}.num_batches_tracked": (),
    }


def published_shapes() -> dict[str, tuple[int, ...]]:
    """The 136 keys of 770-network.pth after dropping `siamese*`, with their shapes."""
    shapes: dict[str, tuple[int, ...]] = {}
    for prefix, layers in SPEC_SHARED_MLPS.items():
        for i, (c_in, c_out) in enumerate(layers):
            shapes[f"{prefix}.{3 * i}.weight"] = (c_out, c_in, 1, 1)
            shapes.update(batch_norm_keys(f"{prefix}.{3 * i + 1}", c_out))
    shapes["pointnet2.fc_layer.0.weight"] = (128, 128, 1)
    shapes.update(batch_norm_keys("pointnet2.fc_layer.1", 128))
    shapes["point_score.mlp1.weight"] = (128, 128)
    shapes["point_score.mlp1.bias"] = (128,)
    shapes["point_score.mlp2.weight"] = (1, 128)
    shapes["point_score.mlp2.bias"] = (1,)
    return shapes


def test_spec_enumeration_has_136_keys():
    assert len(published_shapes()) == 136


def fake_published_state_dict(seed: int = 0) -> OrderedDict:
    """Random tensors in the published layout: 136 keys plus 132 `siamese_pointnet.*` copies."""
    generator = torch.Generator().manual_seed(seed)
    state = OrderedDict()
    for key, shape in published_shapes().items():
        if key.endswith("num_batches_tracked"):
            state[key] = torch.tensor(12345)
        elif key.endswith("running_var"):
            state[key] = torch.rand(shape, generator=generator) + 0.1
            state[key][0] = 1e-45  # as in the real file: must survive with eps 1e-5
        else:
            state[key] = torch.randn(shape, generator=generator) * 0.1
    backbone = [key for key in state if key.startswith("pointnet2.")]
    for key in backbone:
        state["siamese_pointnet." + key.removeprefix("pointnet2.")] = state[key].clone()
    assert len(state) == 268 and sum("siamese" in key for key in state) == 132
    return state


def write(path: Path, obj) -> Path:
    torch.save(obj, path)
    return path


def reference_conf(**overrides) -> argparse.Namespace:
    fields = dict(
        pn_radius=[0.1, 0.2, 0.4, 0.8],
        pn_nsample=[32, 32, 32, 32],
        feat_dim=128,
        npoint=4096,
        frame="camera",
        dropout_p=0.3,
        lr=0.001,
    )
    fields.update(overrides)
    return argparse.Namespace(**fields)


def test_published_layout_loads_strictly(tmp_path):
    state = fake_published_state_dict()
    model, metadata = load_pointscore_checkpoint(write(tmp_path / "770-network.pth", state))
    assert not model.training
    assert metadata["checkpoint_format"] == "reference" and metadata["conf"] is None
    loaded = model.state_dict()
    assert set(loaded) == set(published_shapes())
    for key, shape in published_shapes().items():
        assert tuple(loaded[key].shape) == shape, key
        assert torch.equal(loaded[key], state[key]), key
    with torch.inference_mode():
        scores = model(torch.randn(1, 1100, 3) * 0.2)
    assert torch.isfinite(scores).all()


def test_published_layout_with_sibling_conf(tmp_path):
    checkpoint = write(tmp_path / "770-network.pth", fake_published_state_dict())
    write(tmp_path / "conf.pth", reference_conf(pn_radius=[0.1, 0.2, 0.4, 0.9]))
    model, metadata = load_pointscore_checkpoint(checkpoint)
    assert metadata["conf"]["frame"] == "camera" and metadata["conf"]["npoint"] == 4096
    assert model.hyperparameters["pn_radius"] == [0.1, 0.2, 0.4, 0.9]
    assert metadata["hyperparameters"] == model.hyperparameters


def test_incompatible_conf_fails(tmp_path):
    checkpoint = write(tmp_path / "770-network.pth", fake_published_state_dict())
    conf = write(tmp_path / "other_conf.pth", reference_conf(feat_dim=64))
    with pytest.raises(CheckpointError, match="feat_dim 64"):
        load_pointscore_checkpoint(checkpoint, conf_path=conf)
    write(conf, reference_conf(pn_nsample=[32, 32, 32]))
    with pytest.raises(CheckpointError, match="incompatible hyperparameters"):
        load_pointscore_checkpoint(checkpoint, conf_path=conf)
    with pytest.raises(CheckpointError, match="conf.pth file not found"):
        load_pointscore_checkpoint(checkpoint, conf_path=tmp_path / "missing_conf.pth")


def test_missing_key_is_named(tmp_path):
    state = fake_published_state_dict()
    del state["pointnet2.FP_modules.2.mlp.4.running_var"]
    path = write(tmp_path / "broken.pth", state)
    expected = r"missing keys: pointnet2\.FP_modules\.2\.mlp\.4\.running_var \(1\)"
    with pytest.raises(CheckpointError, match=expected) as info:
        load_pointscore_checkpoint(path)
    assert str(path) in str(info.value)


def test_unexpected_key_is_named(tmp_path):
    state = fake_published_state_dict()
    state["point_score.mlp3.weight"] = torch.zeros(1, 128)
    with pytest.raises(CheckpointError, match=r"unexpected keys: point_score\.mlp3\.weight \(1\)"):
        load_pointscore_checkpoint(write(tmp_path / "extra.pth", state))


def test_many_missing_keys_are_summarised(tmp_path):
    state = OrderedDict((k, v) for k, v in fake_published_state_dict().items() if "SA_modules.3" not in k)
    with pytest.raises(CheckpointError, match=r"missing keys: .*\.\.\. \(18 in all\)"):
        load_pointscore_checkpoint(write(tmp_path / "partial.pth", state))


def test_wrong_shape_is_named(tmp_path):
    state = fake_published_state_dict()
    state["point_score.mlp1.weight"] = torch.zeros(64, 128)
    with pytest.raises(
        CheckpointError, match=r"point_score\.mlp1\.weight: expected \(128, 128\), got \(64, 128\)"
    ):
        load_pointscore_checkpoint(write(tmp_path / "shape.pth", state))


def test_non_finite_and_integer_weights_fail(tmp_path):
    state = fake_published_state_dict()
    state["point_score.mlp2.bias"] = torch.tensor([float("nan")])
    with pytest.raises(CheckpointError, match=r"non-finite values in keys: point_score\.mlp2\.bias"):
        load_pointscore_checkpoint(write(tmp_path / "nan.pth", state))
    state = fake_published_state_dict()
    state["point_score.mlp2.bias"] = torch.tensor([1])
    with pytest.raises(CheckpointError, match=r"wrong dtype .* point_score\.mlp2\.bias"):
        load_pointscore_checkpoint(write(tmp_path / "int.pth", state))


@pytest.mark.parametrize("content", [b"", b"not a checkpoint at all", bytes(range(256)) * 10])
def test_corrupt_file_fails_clearly(tmp_path, content):
    path = tmp_path / "corrupt.pth"
    path.write_bytes(content)
    with pytest.raises(CheckpointError, match="corrupt.pth is not a readable checkpoint"):
        load_pointscore_checkpoint(path)


def test_truncated_file_fails_clearly(tmp_path):
    good = write(tmp_path / "good.pth", fake_published_state_dict())
    truncated = tmp_path / "truncated.pth"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        load_pointscore_checkpoint(truncated)


def test_missing_file_and_wrong_content_fail_clearly(tmp_path):
    with pytest.raises(CheckpointError, match="checkpoint file not found"):
        load_pointscore_checkpoint(tmp_path / "absent.pth")
    with pytest.raises(CheckpointError, match="does not hold a state dict"):
        load_pointscore_checkpoint(write(tmp_path / "tensor.pth", torch.zeros(3)))
    with pytest.raises(CheckpointError, match="not tensors: point_score.mlp1.bias"):
        state = fake_published_state_dict()
        state["point_score.mlp1.bias"] = [0.0] * 128
        load_pointscore_checkpoint(write(tmp_path / "list.pth", state))


def test_pickled_object_is_refused(tmp_path):
    # weights_only=True: arbitrary objects are never unpickled.
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        load_pointscore_checkpoint(write(tmp_path / "object.pth", {"model": PointScoreNet()}))


def test_our_format_round_trips_weights_metadata_and_hyperparameters(tmp_path):
    model = PointScoreNet(radii=(0.1, 0.2, 0.4, 0.7), nsamples=(32, 32, 16, 32), dropout_p=0.25)
    reference, _ = load_pointscore_checkpoint(write(tmp_path / "ref.pth", fake_published_state_dict()))
    model.load_state_dict(reference.state_dict())
    user = {"epoch": 17, "val_f_score": 0.364, "notes": "é ✓", "splits": {"train": [1, 2]}}
    path = tmp_path / "ours" / "model.pth"
    save_pointscore_checkpoint(model, path, user)

    raw = torch.load(path, weights_only=True)
    assert len(raw) == 137 and raw[METADATA_KEY].dtype == torch.uint8
    loaded, metadata = load_pointscore_checkpoint(path)
    assert metadata["checkpoint_format"] == "aograsp_drake"
    assert metadata["user"] == user
    assert loaded.hyperparameters == model.hyperparameters == metadata["hyperparameters"]
    for key, value in model.state_dict().items():
        assert torch.equal(loaded.state_dict()[key], value), key
    xyz = torch.randn(1, 1100, 3) * 0.2
    with torch.inference_mode():
        torch.testing.assert_close(loaded(xyz), model.eval()(xyz), rtol=0, atol=0)


def authors_loader(path: Path) -> torch.nn.Module:
    """What the authors' load_model does: drop keys containing 'siamese', load strictly."""
    data = torch.load(path, weights_only=True)
    for key in [key for key in data if "siamese" in key]:
        del data[key]
    model = PointScoreNet()
    model.load_state_dict(data)
    return model


def test_files_without_metadata_stay_loadable_by_the_authors_code(tmp_path):
    model = PointScoreNet()
    plain = tmp_path / "plain.pth"
    save_pointscore_checkpoint(model, plain)
    assert len(torch.load(plain, weights_only=True)) == 136
    authors_loader(plain)
    assert load_pointscore_checkpoint(plain)[1]["checkpoint_format"] == "reference"
    # With metadata, the one extra key must be stripped before the authors' strict load.
    with_metadata = tmp_path / "meta.pth"
    save_pointscore_checkpoint(model, with_metadata, {"epoch": 1})
    with pytest.raises(RuntimeError, match=METADATA_KEY):
        authors_loader(with_metadata)


def test_save_is_atomic_and_leaves_no_temporary_files(tmp_path):
    path = tmp_path / "model.pth"
    save_pointscore_checkpoint(PointScoreNet(), path, {"version": 1})
    before = path.read_bytes()
    with pytest.raises(CheckpointError, match="not JSON-serialisable"):
        save_pointscore_checkpoint(PointScoreNet(), path, {"bad": object()})
    assert path.read_bytes() == before
    save_pointscore_checkpoint(PointScoreNet(), path, {"version": 2})
    assert load_pointscore_checkpoint(path)[1]["user"] == {"version": 2}
    assert sorted(os.listdir(tmp_path)) == ["model.pth"]


def test_bad_metadata_record_fails_clearly(tmp_path):
    state = fake_published_state_dict()
    state[METADATA_KEY] = torch.tensor(list(b"{not json"), dtype=torch.uint8)
    with pytest.raises(CheckpointError, match="not valid UTF-8 JSON"):
        load_pointscore_checkpoint(write(tmp_path / "badjson.pth", state))
    future = b'{"format": "aograsp_drake.pointscore", "format_version": 99}'
    state[METADATA_KEY] = torch.tensor(list(future), dtype=torch.uint8)
    with pytest.raises(CheckpointError, match="format_version 99"):
        load_pointscore_checkpoint(write(tmp_path / "future.pth", state))


@pytest.mark.skipif(
    not os.environ.get("AOGRASP_REFERENCE_CHECKPOINT"),
    reason="set AOGRASP_REFERENCE_CHECKPOINT to the authors' 770-network.pth to check the real file",
)
def test_real_published_checkpoint():
    model, metadata = load_pointscore_checkpoint(os.environ["AOGRASP_REFERENCE_CHECKPOINT"])
    assert set(model.state_dict()) == set(published_shapes())
    cloud = np.random.default_rng(0).normal(scale=0.2, size=(1, 4096, 3)).astype(np.float32)
    with torch.inference_mode():
        scores = model(torch.from_numpy(cloud))
    assert ((scores > 0) & (scores < 1)).all()
