"""`python -m aograsp_drake.train recipe`: the shipped recipe's contents, its checks, and a tiny
run end to end on a dataset generated from bring-your-own objects."""

import csv
import json
import math
import shutil

import numpy as np
import pytest
import torch

from aograsp_drake.learning.checkpoint import METADATA_KEY, load_pointscore_checkpoint
from aograsp_drake.learning.recipe import DEFAULT_RECIPE, load_recipe
from aograsp_drake.learning.train import TrainConfig, TrainingError, _lr_factor
from tests.conftest import run_cli

# A budget a CI core runs in seconds: 1 pre-training step, 10 fine-tuning steps of 2 clouds of
# 512 points. Min-state-positives 1: 20 trials per state give a handful of successes, not 10.
TINY = (
    "--scale",
    "0.004",
    "--set",
    "pretrain.batch_size=2",
    "--set",
    "pretrain.num_points=512",
    "--set",
    "finetune.batch_size=2",
    "--set",
    "finetune.num_points=512",
    "--set",
    "finetune.min_state_positives=1",
    "--set",
    "finetune.lr=3.0e-3",
    "--set",
    "finetune.log_every=1",
)


def test_the_shipped_recipe_pretrains_then_finetunes_and_validates_on_val_only():
    recipe = load_recipe()
    assert [(phase.name, phase.mode, phase.init) for phase in recipe.phases] == [
        ("pretrain", "pretrain", None),
        ("finetune", "finetune", "pretrain"),
    ]
    for phase in recipe.phases:
        # Step-scheduled validation on val alone: the test categories decide nothing.
        assert phase.settings["eval_splits"] == ("val",)
        assert phase.settings["val_every_steps"] >= 1
    finetune = recipe.phases[1].settings
    assert finetune["contrastive"] is False and finetune["min_state_positives"] == 10
    assert finetune["closed_weight"] > 1 and finetune["balance_categories"] is True
    assert recipe.scaled(0.01).phases[1].steps == round(recipe.phases[1].steps * 0.01)


def test_cosine_schedule_warms_up_then_decays_to_its_final_fraction():
    config = TrainConfig(
        mode="finetune",
        data="",
        out="",
        warmup_steps=4,
        lr_schedule="cosine",
        max_steps=104,
        lr_final_fraction=0.1,
    )
    factor = _lr_factor(config)
    assert [factor(step) for step in range(4)] == [0.25, 0.5, 0.75, 1.0]
    assert math.isclose(factor(54), 0.55) and math.isclose(factor(104), 0.1)
    values = [factor(step) for step in range(4, 105)]
    assert all(a >= b for a, b in zip(values, values[1:]))
    constant = _lr_factor(TrainConfig(mode="finetune", data="", out="", warmup_steps=2))
    assert [constant(step) for step in (0, 1, 50)] == [0.5, 1.0, 1.0]


@pytest.mark.parametrize(
    "override, message",
    [
        ("finetune.learning_rate=1", "finetune.*learning_rate.*not a training setting"),
        ("finetune.batch_size=two", "finetune.*batch_size.*not a valid int"),
        ("finetune.max_steps=5", "finetune.*max_steps.*set by the recipe"),
        ("polish.lr=1", "PHASE is one of pretrain, finetune"),
        ("finetune.steps=0", r"phases\[1\].steps: a positive integer"),
        ("finetune.init=later", r"phases\[1\].init: 'later' is not an earlier phase"),
        ("finetune.lr", "expected PHASE.FIELD=VALUE"),
    ],
)
def test_a_bad_recipe_setting_names_the_phase_and_the_field(override, message):
    with pytest.raises(TrainingError, match=message):
        load_recipe(DEFAULT_RECIPE, [override])


def test_a_malformed_recipe_file_is_one_clear_error(tmp_path):
    path = tmp_path / "recipe.yaml"
    path.write_text("phases: [{name: a, mode: finetune, steps: 3}]\nsteps: 4\n")
    with pytest.raises(TrainingError, match="unknown key.*steps"):
        load_recipe(path)
    path.write_text("phases: [{name: a, mode: finetune, steps: 3\n")
    with pytest.raises(TrainingError, match="not valid YAML"):
        load_recipe(path)
    with pytest.raises(TrainingError, match="No such file"):
        load_recipe(tmp_path / "absent.yaml")


@pytest.fixture(scope="module")
def byo_dataset(tmp_path_factory):
    """A dataset generated (by the CLI, as a user would) from two objects of a user's own: two
    copies of library objects in folders of their own, model.sdf + model.json each; Safe also
    makes the val split."""
    from aograsp_drake.objects import resolve_object

    root = tmp_path_factory.mktemp("byo")
    paths = []
    for name, folder in (("Microwave:3", "my_microwave"), ("Safe:5", "my_safe")):
        files = resolve_object(name)
        shutil.copytree(files.model_path.parent, root / folder)
        (root / folder / "model.json").write_text(json.dumps(files.metadata))
        paths.append(str(root / folder / "model.sdf"))
    data = root / "data"
    common = ("--states", "2", "--views", "2", "--trials-per-state", "20", "--workers", "0", "--no-progress")
    for split, objects in (("train", ",".join(paths)), ("val", paths[1])):
        result = run_cli(
            "aograsp_drake.datagen", "--split", split, "--objects", objects, "--out", str(data), *common
        )
        assert result.returncode == 0, result.stderr[-2000:]
    return data


def test_datagen_makes_shards_of_bring_your_own_objects(byo_dataset):
    manifest = json.loads((byo_dataset / "manifest.json").read_text())
    shards = {(s["split"], s["category"], s["state"]) for s in manifest["shards"]}
    assert shards == {
        ("train", "Microwave", "closed"),
        ("train", "Microwave", "open"),
        ("train", "Safe", "closed"),
        ("train", "Safe", "open"),
        ("val", "Safe", "closed"),
        ("val", "Safe", "open"),
    }
    # Named after the user's folder, seeded from the split's own range (val from 100000).
    assert sorted(s["shard"] for s in manifest["shards"]) == [
        "Microwave_my-microwave-model_0_s00",
        "Microwave_my-microwave-model_0_s01",
        "Safe_my-safe-model_100000_s00",
        "Safe_my-safe-model_100000_s01",
        "Safe_my-safe-model_1_s00",
        "Safe_my-safe-model_1_s01",
    ]
    assert manifest["splits"]["train"]["objects"][0].endswith("my_microwave/model.sdf")
    assert sum(s["trials"] for s in manifest["shards"]) == 6 * 20


def test_datagen_refuses_a_missing_object_in_one_line(tmp_path):
    result = run_cli(
        "aograsp_drake.datagen", "--objects", str(tmp_path / "nope.urdf"), "--out", str(tmp_path / "d")
    )
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        f"error: --objects: no such file or folder: {tmp_path / 'nope.urdf'}"
    ]


def _final_weights(run):
    weights = torch.load(run / "pointscore.pt", weights_only=True)
    return {key: value for key, value in weights.items() if key != METADATA_KEY}


def test_tiny_recipe_on_own_objects_trains_resumes_exactly_and_loads_in_predict(byo_dataset, tmp_path):
    run = tmp_path / "run"
    result = run_cli(
        "aograsp_drake.train",
        "recipe",
        "--data",
        str(byo_dataset),
        "--out",
        str(run),
        *TINY,
        "--threads",
        "1",
        "--no-progress",
    )
    assert result.returncode == 0, result.stderr[-3000:]
    summary = json.loads((run / "summary.json").read_text())
    assert summary["complete"] and summary["chosen"] == "finetune/best.pt"
    with (run / "finetune" / "metrics.csv").open(newline="") as stream:
        rows = list(csv.DictReader(stream))
    losses = [float(row["train_loss"]) for row in rows if row["train_loss"]]
    assert len(losses) == 10 and np.mean(losses[-3:]) < 0.5 * np.mean(losses[:3]), losses
    # Validated on val alone, never on test (the dataset has none here; the columns stay empty).
    assert any(row["val_top1"] for row in rows) and not any(row["test_top1"] for row in rows)
    model, metadata = load_pointscore_checkpoint(run / "pointscore.pt")
    assert metadata["user"]["config"]["eval_splits"] == ["val"]
    assert metadata["user"]["config"]["lr_schedule"] == "cosine"

    # The same command again, cut short by its budget and resumed: the same weights.
    again = tmp_path / "again"
    args = (
        "aograsp_drake.train",
        "recipe",
        "--data",
        str(byo_dataset),
        "--out",
        str(again),
        *TINY,
        "--threads",
        "1",
        "--no-progress",
    )
    cut = run_cli(*args, "--max-minutes", "0.05")
    assert cut.returncode in (0, 130), cut.stderr[-3000:]
    if cut.returncode == 130:
        assert "--resume continues it" in cut.stderr
        assert not (again / "pointscore.pt").exists()
        refused = run_cli(*args)
        assert refused.returncode == 2 and "pass --resume" in refused.stderr
        resumed = run_cli(*args, "--resume")
        assert resumed.returncode == 0, resumed.stderr[-3000:]
    first, second = _final_weights(run), _final_weights(again)
    assert first.keys() == second.keys()
    assert all(torch.equal(first[key], second[key]) for key in first)

    # A resume with another recipe is refused rather than mixed.
    other = run_cli(*args[:-1], "--set", "finetune.lr=1.0e-3", "--resume")
    assert other.returncode == 2 and "another recipe" in other.stderr

    # The weights load in predict.
    cloud = tmp_path / "cloud.npy"
    with np.load(next((byo_dataset / "shards").glob("Safe_*_s01.npz"))) as shard:
        np.save(cloud, shard["points_C"][0])
    predicted = run_cli(
        "aograsp_drake.predict",
        str(cloud),
        "--checkpoint",
        str(run / "pointscore.pt"),
        "--out",
        str(tmp_path / "p.npz"),
    )
    assert predicted.returncode == 0, predicted.stderr[-2000:]
    with np.load(tmp_path / "p.npz") as out:
        assert np.isfinite(out["scores"]).all() and len(out["scores"]) == 4096
