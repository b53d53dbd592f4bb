"""Point-score quality metrics (paper Table V style) and the top-1 "on a positive region" rate.

Thresholds, and why: the network's output is a sigmoid, so a point is *predicted* graspable when
its score >= 0.5. A point is *truly* graspable when its dense heatmap value is > 0, i.e. it lies
in the support of the pseudo-ground truth (within r / lambda_+ = 2 cm of a positive grasp point
under the paper's heatmap rule). The paper's numbers point to per-point counting over whole
clouds: its worst row (no pre-training + binary labels) scores F = 2.8 / accuracy = 50.5, which
is what a classifier flagging half of all points at random gives when ~1.4 % of the points are
positive (precision ~ 1.4 %, recall 50 %, F = 2 * 0.014 * 0.5 / 0.514 = 2.8 %). So accuracy is
the plain fraction of correctly classified points, and F-score is the F1 of the positive class.

Aggregation: counts (TP, FP, FN, TN) are pooled over every point of every cloud of a split
(micro-averaging), so that clouds with no positive points (F undefined per cloud) still count.
The top-1 rate is per cloud: the fraction of clouds whose highest-scoring point has heatmap > 0
(the point a grasp would be planned at). Both thresholds are parameters.

Threshold-free extras (ours, not the paper's): an under-confident model that scores every
point below 0.5 has F = 0 whatever its ranking, so the same pooled points also give the
average precision of the scores as a ranking of graspable points, and the best F over all
score thresholds (with that threshold). Both come from score histograms per class
(`HISTOGRAM_BINS` equal bins on [0, 1]: scores within one bin count as tied), so the memory
stays constant however many clouds are pooled. `compute(calibrated_threshold=t)` adds F-score
and accuracy at a threshold chosen elsewhere (e.g. the best one on another split), from the
same histograms: a held-out operating point for a model whose score scale is not the paper's.
"""

import math
from dataclasses import dataclass, field

import torch

SCORE_THRESHOLD = 0.5
HEATMAP_THRESHOLD = 0.0
HISTOGRAM_BINS = 4096


def _empty_histogram() -> torch.Tensor:
    return torch.zeros(HISTOGRAM_BINS, dtype=torch.float64)


@dataclass
class PointScoreMetrics:
    """Accumulates per-point confusion counts and top-1 hits over batches; `compute()` summarises."""

    score_threshold: float = SCORE_THRESHOLD
    heatmap_threshold: float = HEATMAP_THRESHOLD
    true_positives: int = 0
    false_positives: int = 0
    false_negatives: int = 0
    true_negatives: int = 0
    top1_hits: int = 0
    clouds: int = 0
    positive_histogram: torch.Tensor = field(default_factory=_empty_histogram)
    negative_histogram: torch.Tensor = field(default_factory=_empty_histogram)

    def update(self, scores: torch.Tensor, heatmap: torch.Tensor) -> None:
        """scores, heatmap: (B, N) or (N,) for one cloud."""
        scores, heatmap = scores.detach(), heatmap.detach().to(scores.device)
        if scores.shape != heatmap.shape:
            raise ValueError(
                f"scores {tuple(scores.shape)} and heatmap {tuple(heatmap.shape)} differ in shape"
            )
        if scores.ndim == 1:
            scores, heatmap = scores[None], heatmap[None]
        predicted = scores >= self.score_threshold
        positive = heatmap > self.heatmap_threshold
        self.true_positives += int((predicted & positive).sum())
        self.false_positives += int((predicted & ~positive).sum())
        self.false_negatives += int((~predicted & positive).sum())
        self.true_negatives += int((~predicted & ~positive).sum())
        bins = (scores.double().clamp(0.0, 1.0) * HISTOGRAM_BINS).long().clamp_max(HISTOGRAM_BINS - 1).cpu()
        positive_cpu = positive.cpu()
        self.positive_histogram += torch.bincount(bins[positive_cpu], minlength=HISTOGRAM_BINS)
        self.negative_histogram += torch.bincount(bins[~positive_cpu], minlength=HISTOGRAM_BINS)
        best = scores.argmax(dim=1, keepdim=True)
        self.top1_hits += int(positive.gather(1, best).sum())
        self.clouds += scores.shape[0]

    def compute(self, calibrated_threshold: float | None = None) -> dict[str, float]:
        """{"fscore", "accuracy", "precision", "recall", "top1_positive_rate",
        "positive_fraction", "average_precision", "best_fscore", "best_threshold"} as
        fractions in [0, 1] (NaN where undefined: nothing counted, or no positive point for
        the ranking metrics), and "clouds". Precision (recall) is 0 when nothing is predicted
        (truly) positive, as is F. With `calibrated_threshold` t, also "calibrated_threshold",
        "calibrated_fscore" and "calibrated_accuracy": scores >= t predicted positive (t is
        rounded to a histogram bin edge)."""
        points = self.true_positives + self.false_positives + self.false_negatives + self.true_negatives
        if points == 0:
            nan = float("nan")
            return {
                "fscore": nan,
                "accuracy": nan,
                "precision": nan,
                "recall": nan,
                "top1_positive_rate": nan,
                "positive_fraction": nan,
                "average_precision": nan,
                "best_fscore": nan,
                "best_threshold": nan,
                "clouds": 0,
            }
        actual_positive = self.true_positives + self.false_negatives
        precision, recall, fscore = _precision_recall_fscore(
            self.true_positives, self.false_positives, self.false_negatives
        )
        return {
            "fscore": fscore,
            "accuracy": (self.true_positives + self.true_negatives) / points,
            "precision": precision,
            "recall": recall,
            "top1_positive_rate": self.top1_hits / self.clouds,
            "positive_fraction": actual_positive / points,
            **self._ranking_metrics(),
            **(self._at_threshold(calibrated_threshold) if calibrated_threshold is not None else {}),
            "clouds": self.clouds,
        }

    def _at_threshold(self, threshold: float) -> dict[str, float]:
        if math.isnan(threshold):  # no threshold to calibrate with
            nan = float("nan")
            return {"calibrated_threshold": nan, "calibrated_fscore": nan, "calibrated_accuracy": nan}
        edge = min(max(round(threshold * HISTOGRAM_BINS), 0), HISTOGRAM_BINS)
        true_positives = float(self.positive_histogram[edge:].sum())
        false_positives = float(self.negative_histogram[edge:].sum())
        false_negatives = float(self.positive_histogram[:edge].sum())
        true_negatives = float(self.negative_histogram[:edge].sum())
        fscore = _precision_recall_fscore(true_positives, false_positives, false_negatives)[2]
        points = true_positives + false_positives + false_negatives + true_negatives
        return {
            "calibrated_threshold": edge / HISTOGRAM_BINS,
            "calibrated_fscore": fscore,
            "calibrated_accuracy": (true_positives + true_negatives) / points if points else float("nan"),
        }

    def _ranking_metrics(self) -> dict[str, float]:
        # Thresholds at the bins' lower edges, from the highest down: counts of scores >= each.
        true_positives = self.positive_histogram.flip(0).cumsum(0)
        predicted = true_positives + self.negative_histogram.flip(0).cumsum(0)
        total_positive = float(true_positives[-1])
        if total_positive == 0:
            nan = float("nan")
            return {"average_precision": nan, "best_fscore": nan, "best_threshold": nan}
        precision = true_positives / predicted.clamp_min(1)
        recall = true_positives / total_positive
        recall_gain = torch.diff(recall, prepend=recall.new_zeros(1))
        fscore = 2 * precision * recall / (precision + recall).clamp_min(1e-12)
        best = int(fscore.argmax())
        return {
            "average_precision": float((recall_gain * precision).sum()),
            "best_fscore": float(fscore[best]),
            "best_threshold": (HISTOGRAM_BINS - 1 - best) / HISTOGRAM_BINS,
        }


def _precision_recall_fscore(true_positives, false_positives, false_negatives) -> tuple[float, float, float]:
    """0 where undefined (nothing predicted or truly positive), as is F then."""
    predicted, actual = true_positives + false_positives, true_positives + false_negatives
    precision = true_positives / predicted if predicted else 0.0
    recall = true_positives / actual if actual else 0.0
    fscore = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    return precision, recall, fscore


def point_score_metrics(
    scores: torch.Tensor,
    heatmap: torch.Tensor,
    score_threshold: float = SCORE_THRESHOLD,
    heatmap_threshold: float = HEATMAP_THRESHOLD,
) -> dict[str, float]:
    """The metrics of one batch of clouds, scores and heatmap (B, N)."""
    accumulator = PointScoreMetrics(score_threshold, heatmap_threshold)
    accumulator.update(scores, heatmap)
    return accumulator.compute()
