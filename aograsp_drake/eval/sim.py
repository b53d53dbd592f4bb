"""The paper's simulation protocol on a generated dataset's held-out clouds.

Every cloud of the `val` split (held-out instances of the train categories) and the `test`
split (the test categories), closed and open states, as the generator rendered it from a
random viewpoint: each policy scores the cloud, its top-1 proposal is executed with the
floating-gripper protocol in that object state (spawn open, collision check, close, pull
along the ground-truth actuation direction), success as in labelling. One job per object
state and policy, so that adding a policy to a finished evaluation runs only the new jobs; a
worker keeps its last object state (lab and cloud normals) for the next job of that state.
"""

from __future__ import annotations

import numpy as np

from aograsp_drake.datagen.splits import HELD_OUT_SPLITS
from aograsp_drake.datagen.storage import load_manifest, shard_info
from aograsp_drake.eval.policies import ORACLE, PolicySpec
from aograsp_drake.grasping.proposals import RANKING
from aograsp_drake.vocabulary import Outcome

# Top-1 is the best score x quality among the 64 highest-scoring points: the pool the ranking
# was chosen with (grasping/proposals.py), a third of the runner's 200 and of its orientation
# search, which runs once per evaluated cloud here.
TOP1_CANDIDATE_POOL = 64


class SimEvalError(ValueError):
    pass


def plan_sim_jobs(
    data_dir,
    specs: list[PolicySpec],
    clouds_per_state: int | None = None,
    states_per_category: int | None = None,
    seed: int = 0,
) -> list[dict]:
    """One job per stored object state of the held-out splits and policy (state-major).

    clouds_per_state: evenly spaced clouds of each state (None: all). states_per_category:
    per (split, category, closed/open) at most this many states (None: all) — `--quick`.
    """
    manifest = load_manifest(data_dir)
    if manifest is None:
        raise SimEvalError(
            f"--data {data_dir}: no manifest.json; generate the held-out splits with "
            "`python -m aograsp_drake.datagen --split val ...` and `--split test ...`"
        )
    shards = [s for s in manifest["shards"] if s["split"] in HELD_OUT_SPLITS and s["clouds"] > 0]
    if not shards:
        raise SimEvalError(
            f"--data {data_dir}: no val/test shards; generate them with "
            "`python -m aograsp_drake.datagen --split val|test ...`"
        )
    labels = dict(manifest.get("heatmap", {}), datagen_version=manifest.get("datagen_version"))
    jobs, taken = [], {}
    for s in sorted(
        shards,
        key=lambda s: (
            HELD_OUT_SPLITS.index(s["split"]),
            s["category"],
            s["instance_seed"],
            s["state_index"],
        ),
    ):
        cell = (s["split"], s["category"], s["state"])
        taken[cell] = taken.get(cell, 0) + 1
        if states_per_category is not None and taken[cell] > states_per_category:
            continue
        count = s["clouds"] if clouds_per_state is None else min(clouds_per_state, s["clouds"])
        clouds = np.unique(np.linspace(0, s["clouds"] - 1, count).round().astype(int)).tolist()
        jobs += [
            dict(
                protocol="sim",
                data=str(data_dir),
                shard=s["file"],
                unit_key=s.get("unit_key", ""),
                split=s["split"],
                category=s["category"],
                instance=s["instance"],
                state=s["state"],
                clouds=clouds,
                policy=spec.to_dict(),
                seed=seed,
                proposals=dict(ranking=RANKING, candidate_pool=TOP1_CANDIDATE_POOL),
                # The oracle ranks by the stored heatmaps: relabelled data is a new result.
                **({"heatmap": labels} if spec.name == ORACLE else {}),
            )
            for spec in specs
        ]
    return jobs


_SCORERS: dict = {}
_STATE: dict = {}  # this worker's last object state: {key: (lab, {cloud: normals_C})}


def cached_policy_scorer(spec: dict):
    """One scorer per policy and worker process (the network loads once)."""
    from aograsp_drake.grasping import make_policy_scorer

    key = (spec["name"], spec["checkpoint"], spec["checkpoint_sha256"])
    if key not in _SCORERS:
        _SCORERS[key] = make_policy_scorer(spec["name"], spec["checkpoint"] or None)
    return _SCORERS[key]


def run_sim_job(job: dict) -> list[dict]:
    """Records (one per cloud) of one policy in one object state."""
    import time
    from pathlib import Path

    from aograsp_drake.floating_gripper import FloatingGripperLab
    from aograsp_drake.grasping import propose_grasps
    from aograsp_drake.objects import resolve_object
    from aograsp_drake.perception.normals import estimate_normals

    with np.load(Path(job["data"]) / job["shard"], allow_pickle=False) as data:
        info = shard_info(data)
        points_all, X_WC_all, heatmaps = data["points_C"], data["X_WC"], data["heatmap"]
    state_key = (job["instance"], job["unit_key"], job["shard"])
    if state_key not in _STATE:
        _STATE.clear()
        _STATE[state_key] = (FloatingGripperLab(resolve_object(job["instance"]), info["joint_positions"]), {})
    lab, normals = _STATE[state_key]
    spec = job["policy"]
    records = []
    for cloud in job["clouds"]:
        points_C = points_all[cloud].astype(np.float64)
        if cloud not in normals:
            normals[cloud] = estimate_normals(points_C).astype(np.float64)
        normals_C = normals[cloud]
        rng = np.random.default_rng([job["seed"], info["instance_seed"], info["state_index"], cloud])
        tic = time.perf_counter()
        if spec["name"] == ORACLE:  # ties (heatmap 0 almost everywhere) broken at random
            scores = heatmaps[cloud].astype(np.float64) + 1e-6 * rng.random(len(points_C))
        else:
            scores = cached_policy_scorer(spec).score_points(points_C, normals_C, rng)
        proposals = propose_grasps(
            points_C,
            normals_C,
            scores,
            top_k=1,
            candidate_pool=job["proposals"]["candidate_pool"],
            ranking=job["proposals"]["ranking"],
        )
        predict_time = time.perf_counter() - tic
        record = dict(
            protocol="sim",
            split=job["split"],
            category=job["category"],
            instance=job["instance"],
            state=job["state"],
            shard=Path(job["shard"]).stem,
            cloud=int(cloud),
            policy=spec["label"],
            predict_time=round(predict_time, 4),
        )
        if not proposals:
            records.append(
                dict(
                    record,
                    success=False,
                    outcome=Outcome.NO_PROPOSAL.value,
                    part_link="",
                    joint_displacement=0.0,
                )
            )
            continue
        # The generator's object sits at X_WO = I, so X_OG = X_WC X_CG.
        X_OG = X_WC_all[cloud] @ proposals[0].X_CG
        result = lab.run_trial(X_OG)
        records.append(
            dict(
                record,
                success=bool(result.success),
                outcome=result.outcome,
                part_link=result.part_link,
                joint_displacement=round(float(result.joint_displacement), 6),
                score=round(float(proposals[0].score), 6),
                point_index=proposals[0].point_index,
            )
        )
    return records
