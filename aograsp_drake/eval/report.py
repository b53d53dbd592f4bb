"""Report of an evaluation: markdown + CSV tables in the shape of the paper's Tables II
(simulation) and III (real world), 95 % Wilson intervals and n in every cell, a failure-reason
breakdown per policy, a bar chart, side by side with the paper's numbers (a different
benchmark: PartNet-Mobility objects in PyBullet and a real Franka). Pure: no pydrake.
"""

from __future__ import annotations

import collections
import csv
import io
import math
from collections.abc import Callable
from pathlib import Path

from aograsp_drake.atomic_io import atomic_write_bytes
from aograsp_drake.eval.stats import rate_cell, wilson_interval
from aograsp_drake.vocabulary import Outcome, Policy

# The paper's top-1 success rates (%), `../shared/aograsp_paper.md`. CGN is the rigid-object
# grasp planner our `rigid` policy stands in for.
PAPER_SIM = {
    "AO-Grasp": {
        "all": 45.0,
        "train cat. closed": 40.0,
        "train cat. open": 56.1,
        "test cat. closed": 37.4,
        "test cat. open": 48.0,
    },
    "CGN": {
        "all": 35.0,
        "train cat. closed": 29.0,
        "train cat. open": 46.8,
        "test cat. closed": 21.7,
        "test cat. open": 43.7,
    },
    "no pre-training": {
        "all": 41.7,
        "train cat. closed": 34.5,
        "train cat. open": 59.3,
        "test cat. closed": 28.3,
        "test cat. open": 47.4,
    },
    "no pre-training, binary labels": {
        "all": 42.2,
        "train cat. closed": 41.5,
        "train cat. open": 60.4,
        "test cat. closed": 33.9,
        "test cat. open": 39.8,
    },
}
PAPER_REALWORLD = {
    "AO-Grasp": {
        "all": 67.5,
        "closed": 57.1,
        "open": 76.6,
        "handle=cylindrical": 87.5,
        "handle=lshaped": 62.5,
        "handle=smooth_hold": 75.0,
        "handle=textured_hold": 37.5,
        "hinge=right": 100.0,
        "hinge=left": 100.0,
        "hinge=up": 37.5,
        "hinge=down": 87.5,
    },
    "CGN": {
        "all": 33.3,
        "closed": 10.7,
        "open": 53.1,
        "handle=cylindrical": 0.0,
        "handle=lshaped": 12.5,
        "handle=smooth_hold": 0.0,
        "handle=textured_hold": 0.0,
        "hinge=right": 62.5,
        "hinge=left": 50.0,
        "hinge=up": 37.5,
        "hinge=down": 87.5,
    },
}
SIM_COLUMNS = ("all", "train cat. closed", "train cat. open", "test cat. closed", "test cat. open")
REALWORLD_COLUMNS = ("all", "closed", "open")


def _sim_groups(record: dict) -> list[str]:
    split = "train cat." if record["split"] == "val" else "test cat."
    return ["all", f"{split} {record['state']}"]


def _realworld_groups(record: dict) -> list[str]:
    return ["all", record["state"], f"{record['state']}: {record['cell']}"]


def _policies(records: list[dict]) -> list[str]:
    return list(dict.fromkeys(r["policy"] for r in records))


def tally(records: list[dict], groups_of: Callable[[dict], list[str]]) -> dict:
    """{(policy, group): [successes, n]}."""
    counts = collections.defaultdict(lambda: [0, 0])
    for r in records:
        for group in groups_of(r):
            cell = counts[(r["policy"], group)]
            cell[0] += bool(r["success"])
            cell[1] += 1
    return counts


def markdown_table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def _rate_rows(counts: dict, policies: list[str], columns) -> list[list[str]]:
    return [[p] + [rate_cell(*counts.get((p, c), (0, 0))) for c in columns] for p in policies]


def _ratio_lines(counts: dict, policies: list[str], columns) -> list[str]:
    """aograsp-vs-rigid success ratios, the paper's way of comparing policies."""
    lines = []
    for p in [p for p in policies if p.startswith(Policy.AOGRASP)]:
        for baseline in (Policy.RIGID, Policy.RANDOM):
            if baseline not in policies:
                continue
            parts = []
            for c in columns:
                (a, n_a), (b, n_b) = counts.get((p, c), (0, 0)), counts.get((baseline, c), (0, 0))
                if n_a and n_b and b:
                    parts.append(f"{c} {a / n_a / (b / n_b):.2f}×")
                elif n_a and n_b:  # no baseline success: a ratio says nothing, the counts do
                    parts.append(f"{c} {a}/{n_a} vs 0/{n_b}")
            if parts:
                lines.append(f"- {p} / {baseline}: " + ", ".join(parts))
    return lines


def _failure_table(records: list[dict], policies: list[str]) -> str:
    outcomes = sorted({r["outcome"] for r in records}, key=lambda o: (o != Outcome.SUCCESS, o))
    counts = collections.Counter((r["policy"], r["outcome"]) for r in records)
    totals = collections.Counter(r["policy"] for r in records)
    rows = [
        [p]
        + [
            f"{counts[(p, o)]} ({100 * counts[(p, o)] / totals[p]:.0f} %)" if counts[(p, o)] else "0"
            for o in outcomes
        ]
        + [str(totals[p])]
        for p in policies
    ]
    return markdown_table(["policy"] + outcomes + ["n"], rows)


# Where an arm episode's failure happened, by its outcome.
FAILURE_PHASES = {
    "planning": (Outcome.NO_POINTS, Outcome.NO_FEASIBLE_GRASP),
    "close": (Outcome.MISSED,),
    "pull": (Outcome.NOT_ACTUATED, Outcome.SLIPPED, Outcome.CLOSED_INSTEAD),
}


def _failure_phase_table(records: list[dict], policies: list[str]) -> str:
    """Failed episodes by the phase they ended in, how many of them had an approach that
    stopped on contact (guarded), and how many pulls held no moving part (`not_actuated` with
    no target part: the grasp was on the object's body, or on nothing, which no pull opens)."""
    columns = [
        *FAILURE_PHASES,
        "other",
        "of which the approach stopped on contact",
        "of which the pull held no moving part",
    ]
    rows = []
    for p in policies:
        failed = [r for r in records if r["policy"] == p and not r["success"]]
        by_phase = collections.Counter(
            next((phase for phase, outcomes in FAILURE_PHASES.items() if r["outcome"] in outcomes), "other")
            for r in failed
        )
        guarded = sum(1 for r in failed if r.get("guarded_stops", 0) > 0)
        holding_no_part = sum(
            1 for r in failed if r["outcome"] == Outcome.NOT_ACTUATED and r.get("target_part") == ""
        )
        rows.append(
            [p]
            + [str(by_phase[c]) for c in [*FAILURE_PHASES, "other"]]
            + [str(guarded), str(holding_no_part)]
        )
    return markdown_table(["policy (failed episodes)"] + columns, rows)


# Pads' contact normals this far from opposite at the end of a close press on two faces of one
# edge or corner (systems/episode_monitor.pad_wedge_angle_deg): a wedge, not a pinch.
WEDGE_ANGLE_DEG = 45.0
# The attempts whose pads closed on something or nothing: those that ended in the close or the pull.
CLOSED_ATTEMPT_OUTCOMES = (Outcome.SUCCESS, *FAILURE_PHASES["pull"], *FAILURE_PHASES["close"])


def _pad_contact_table(records: list[dict], policies: list[str]) -> str | None:
    """Every attempt that closed the pads, by its outcome and how the pads met the part at the
    end of the close (the simulator's contacts, an evaluation diagnostic the planner never
    sees); None when the records predate `pad_wedge_angle_deg`."""
    attempts = [(r["policy"], a) for r in records for a in r.get("attempts", [])]
    if not any("pad_wedge_angle_deg" in a for _, a in attempts):
        return None
    rows = []
    for p in policies:
        for outcome in CLOSED_ATTEMPT_OUTCOMES:
            angles = [
                a.get("pad_wedge_angle_deg", math.nan)
                for policy, a in attempts
                if policy == p and a.get("outcome") == outcome
            ]
            if not angles:
                continue
            wedge = sum(1 for x in angles if x >= WEDGE_ANGLE_DEG)
            pinch = sum(1 for x in angles if x < WEDGE_ANGLE_DEG)
            rows.append(
                [p, str(outcome), str(len(angles)), str(len(angles) - wedge - pinch), str(pinch), str(wedge)]
            )
    return markdown_table(
        [
            "policy",
            "attempt outcome",
            "attempts",
            "a pad touched nothing",
            f"pads on opposite faces (< {WEDGE_ANGLE_DEG:g}°)",
            f"on two faces of an edge or corner (>= {WEDGE_ANGLE_DEG:g}°)",
        ],
        rows,
    )


def _skip_reason_table(records: list[dict], policies: list[str]) -> str | None:
    """The `no_feasible_grasp` episodes by why their proposals were skipped (the reasons of all
    proposals each episode passed over), or None when the records predate `skip_reasons`."""
    if not any("skip_reasons" in r for r in records):
        return None
    reasons = sorted({k for r in records for k in r.get("skip_reasons", {})})
    rows = []
    for p in policies:
        ended = [r for r in records if r["policy"] == p and r["outcome"] == Outcome.NO_FEASIBLE_GRASP]
        totals = collections.Counter()
        for r in ended:
            totals.update(r.get("skip_reasons", {}))
        rows.append([p, str(len(ended))] + [str(totals[k]) for k in reasons])
    return markdown_table(
        ["policy", "no_feasible_grasp episodes", *(f"proposals: {k}" for k in reasons)], rows
    )


def _paper_table(paper: dict, columns) -> str:
    rows = [
        [name] + [f"{values[c]:.1f}" if c in values else "–" for c in columns]
        for name, values in paper.items()
    ]
    return markdown_table(["paper (different benchmark)"] + list(columns), rows)


def _csv_rows(counts: dict, table: str) -> list[list]:
    rows = []
    for (policy, group), (k, n) in counts.items():
        lo, hi = wilson_interval(k, n)
        rows.append([table, policy, group, k, n, f"{k / n:.4f}" if n else "", f"{lo:.4f}", f"{hi:.4f}"])
    return rows


def build_report(
    protocol: str,
    records: list[dict],
    title: str,
    command: str = "",
    replays: dict[str, str] | None = None,
    paper_suite: bool = True,
) -> tuple[str, str]:
    """(markdown, csv) of a protocol's records. `paper_suite`: realworld records come from the
    paper-shaped suite, so the paper's Table III goes beside them (not for another suite)."""
    policies = _policies(records)
    out = [f"# {title}", ""]
    if command:
        out += ["Made with:", "", f"    {command}", ""]
    out += [f"{len(records)} episodes; every cell: success % [95 % Wilson interval] (successes/n).", ""]
    if protocol == "sim":
        counts = tally(records, _sim_groups)
        out += [
            "## Top-1 success, simulation protocol (cf. the paper's Table II)",
            "",
            markdown_table(["policy", *SIM_COLUMNS], _rate_rows(counts, policies, SIM_COLUMNS)),
            "",
        ]
        out += _ratio_lines(counts, policies, ("all", "train cat. closed", "test cat. closed")) + [""]
        per_category = tally(
            records, lambda r: [f"{'train' if r['split'] == 'val' else 'test'} {r['state']} {r['category']}"]
        )
        groups = sorted({g for _, g in per_category})
        out += [
            "## Per category",
            "",
            markdown_table(
                ["state / category", *policies],
                [[g] + [rate_cell(*per_category.get((p, g), (0, 0))) for p in policies] for g in groups],
            ),
            "",
        ]
        out += [
            "## The paper's numbers (PartNet-Mobility in PyBullet, n = 1400: not this benchmark)",
            "",
            _paper_table(PAPER_SIM, SIM_COLUMNS),
            "",
        ]
        csv_rows = _csv_rows(counts, "table_ii") + _csv_rows(per_category, "per_category")
    elif protocol == "realworld":
        counts = tally(records, _realworld_groups)
        out += [
            "## Success, real-world-style suite (cf. the paper's Table III)" if paper_suite else "## Success",
            "",
            markdown_table(["policy", *REALWORLD_COLUMNS], _rate_rows(counts, policies, REALWORLD_COLUMNS)),
            "",
        ]
        out += _ratio_lines(counts, policies, REALWORLD_COLUMNS) + [""]
        cells = sorted({g for _, g in counts if ": " in g})
        out += [
            "## Per cell (closed: by handle or object; open: by hinge axis or object)"
            if paper_suite
            else "## Per cell",
            "",
            markdown_table(
                ["cell", *policies],
                [[g] + [rate_cell(*counts.get((p, g), (0, 0))) for p in policies] for g in cells],
            ),
            "",
        ]
        if paper_suite:
            paper_columns = list(REALWORLD_COLUMNS) + [c for c in PAPER_REALWORLD["AO-Grasp"] if "=" in c]
            out += [
                "## The paper's numbers (a real Franka, ZED2 depth, SAM masks, 120 scenes: not this benchmark)",
                "",
                _paper_table(PAPER_REALWORLD, paper_columns),
                "",
            ]
        csv_rows = _csv_rows(counts, "table_iii")
    else:
        raise ValueError(f"unknown protocol {protocol!r}")
    out += ["## Outcomes per policy (failure reasons)", "", _failure_table(records, policies), ""]
    if protocol == "realworld":
        out += ["## Where the failed episodes ended", "", _failure_phase_table(records, policies), ""]
        skips = _skip_reason_table(records, policies)
        if skips is not None:
            out += ["## Why no proposal was feasible (planning)", "", skips, ""]
        pads = _pad_contact_table(records, policies)
        if pads is not None:
            out += ["## How the pads met the part at the end of each close (all attempts)", "", pads, ""]
    if replays:
        out += [
            "## Replays (self-contained Meshcat HTML; regenerated by the same command, not committed)",
            "",
        ]
        out += [f"- [{name}]({path})" for name, path in replays.items()] + [""]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["table", "policy", "group", "successes", "n", "rate", "ci95_low", "ci95_high"])
    writer.writerows(sorted(csv_rows))
    return "\n".join(out), buffer.getvalue()


def plot_success(protocol: str, records: list[dict], path: Path) -> None:
    """Grouped bars of success per column of the main table, with Wilson error bars."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    columns = SIM_COLUMNS if protocol == "sim" else REALWORLD_COLUMNS
    counts = tally(records, _sim_groups if protocol == "sim" else _realworld_groups)
    policies = _policies(records)
    width = 0.8 / max(1, len(policies))
    figure, axes = plt.subplots(figsize=(max(6, 1.6 * len(columns)), 3.6))
    x = np.arange(len(columns))
    for i, policy in enumerate(policies):
        rates, errors = [], [[], []]
        for c in columns:
            k, n = counts.get((policy, c), (0, 0))
            lo, hi = wilson_interval(k, n)
            rate = k / n if n else 0.0
            rates.append(100 * rate)
            errors[0].append(max(0.0, 100 * (rate - lo)))  # (clamped: rounding at 0/n and n/n)
            errors[1].append(max(0.0, 100 * (hi - rate)))
        axes.bar(
            x + (i - (len(policies) - 1) / 2) * width, rates, width, yerr=errors, capsize=2, label=policy
        )
    axes.set_xticks(x, columns)
    axes.set_ylabel("success (%)")
    axes.set_ylim(0, 100)
    axes.legend(fontsize=8)
    axes.set_title(f"{protocol}: top-1 success with 95 % Wilson intervals")
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    plt.close(figure)
    atomic_write_bytes(Path(path), buffer.getvalue())
