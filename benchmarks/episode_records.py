"""Episode records of a fixed scene sample, for checking that a refactor changes no behaviour.

    python benchmarks/episode_records.py --out before.jsonl          # on the old commit
    python benchmarks/episode_records.py --out after.jsonl           # on the new one
    python benchmarks/episode_records.py --compare before.jsonl after.jsonl

Runs 6 scenes of `scenarios/realworld` and 6 of `scenarios/procedural_val` (every closed/open
pair of categories represented) with both the `aograsp` and the `rigid` policy, and writes one
JSON line per episode: the episode summary without its timing fields. `--compare` prints the
episodes whose records differ and exits 1 if any do; `--ignore FIELD` leaves out a field that a
change removed or renamed on purpose.
"""

import argparse
import json
import sys
from pathlib import Path

from aograsp_drake.vocabulary import Policy

REPO = Path(__file__).resolve().parents[1]
SCENES = [
    "realworld/closed_cylindrical_0",
    "realworld/open_left_0",
    "realworld/closed_drawer_1",
    "realworld/open_microwave_6",
    "realworld/closed_toaster_oven_0",
    "realworld/open_down_5",
    "procedural_val/closed_box_0",
    "procedural_val/open_dishwasher_1",
    "procedural_val/closed_microwave_2",
    "procedural_val/open_safe_0",
    "procedural_val/closed_trashcan_3",
    "procedural_val/open_microwave_1",
]
POLICY_NAMES = (Policy.AOGRASP, Policy.RIGID)
# Fields that measure the machine, not the episode.
TIMING_FIELDS = {"wall_time", "build_time", "realtime_factor"}


def record_episodes(out: Path) -> None:
    from aograsp_drake.episode import run_episode
    from aograsp_drake.scenario import load_scenario

    with out.open("w") as f:
        for scene in SCENES:
            for policy in POLICY_NAMES:
                scenario = load_scenario(REPO / "scenarios" / f"{scene}.yaml", [f"policy.name={policy}"])
                summary = run_episode(scenario)
                record = {k: v for k, v in summary.items() if k not in TIMING_FIELDS}
                f.write(json.dumps({"scene": scene, **record}, sort_keys=True) + "\n")
                f.flush()
                print(f"{scene:40s} {policy:8s} {summary['outcome']}", flush=True)


def compare(before: Path, after: Path, ignore: tuple[str, ...] = ()) -> int:
    def load(path):
        rows = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
        return {
            (row["scene"], row["policy"]): {k: v for k, v in row.items() if k not in ignore} for row in rows
        }

    old, new = load(before), load(after)
    differing = 0
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        if a == b:
            continue
        differing += 1
        if a is None or b is None:
            print(f"{key}: only in {'after' if a is None else 'before'}")
            continue
        fields = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        print(f"{key}: " + ", ".join(f"{k}: {a.get(k)!r} -> {b.get(k)!r}" for k in fields))
    print(f"{len(set(old) | set(new)) - differing} identical, {differing} differ")
    return 1 if differing else 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="write the records here (JSON lines)")
    parser.add_argument("--compare", nargs=2, type=Path, metavar=("BEFORE", "AFTER"))
    parser.add_argument("--ignore", action="append", default=[], metavar="FIELD", help="with --compare")
    args = parser.parse_args(argv)
    if args.compare:
        return compare(*args.compare, ignore=tuple(args.ignore))
    if not args.out:
        parser.error("give --out or --compare")
    record_episodes(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
