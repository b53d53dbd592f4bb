"""Training losses of the AO-Grasp point predictor (paper summary: ../shared/aograsp_paper.md).

Hardest-contrastive loss (Siamese pre-training, also part of the fine-tuning loss). For one
pair of views v (features f) and v' (features f'), with Z the sampled matched pairs (i in v,
j in v'), N_v and N_v' the random negatives of each view:

    L_HC = sum_{(i,j) in Z} [ max(0, ||f_i - f'_j|| - m_p)^2 / |Z|
                              + max(0, m_n - min_{k in N_v'} ||f_i - f'_k||)^2 / (2|N|)
                              + max(0, m_n - min_{k in N_v}  ||f'_j - f_k||)^2 / (2|N|) ]

Interpretation choices (the summary's formula leaves them open):

- "the minima over the negatives of the other view": the hardest negative of f_i is searched
  among view v''s negatives and that of f'_j among view v's, each excluding the pair's own true
  match (k == j, resp. k == i); if every negative is excluded the term is 0. Nothing else is
  excluded: we do not know which other points lie physically close to the match, so a negative
  next to it can still be one (FCGF, where this loss comes from, uses a distance threshold).
- The normalisers are taken literally: |Z| and |N| are the numbers actually sampled (fewer than
  64 / 10 when a view has fewer matches / points). Summed over |Z| = 64 pairs, the negative
  terms therefore weigh |Z| / |N| = 6.4 times as much as a mean over pairs would; FCGF instead
  averages them over the pairs (with weight 1/2 each). We follow the formula as printed.
- One set of |N| negatives per view and item, shared by all its pairs (the min over k in N).
- Distances are Euclidean on the raw (not normalised) 128-D features.
- Batched: each item of the batch is a separate pair of views with its own sampled pairs and
  negatives; the batch loss is the mean of the per-item losses over items that have at least
  one match (so the scale does not depend on the batch size).
"""

from collections.abc import Sequence

import torch

DEFAULT_NUM_PAIRS = 64
DEFAULT_NUM_NEGATIVES = 10
DEFAULT_MARGIN_POS = 0.1
DEFAULT_MARGIN_NEG = 1.4
HC_WEIGHT = 3.0
MSE_WEIGHT = 1.0
# Floor under squared distances before the square root: d/dx sqrt(x) is infinite at 0, which
# would turn identical features into NaN gradients. sqrt(1e-12) = 1e-6 is far below any margin.
_MIN_SQUARED_DISTANCE = 1e-12


def _euclidean(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Row-wise distances between a (..., F) and b (..., F), safe to differentiate at 0."""
    return (a - b).square().sum(dim=-1).clamp_min(_MIN_SQUARED_DISTANCE).sqrt()


def hardest_contrastive_loss_from_samples(
    features_a: torch.Tensor,
    features_b: torch.Tensor,
    pairs: torch.Tensor,
    negatives_a: torch.Tensor,
    negatives_b: torch.Tensor,
    margin_pos: float = DEFAULT_MARGIN_POS,
    margin_neg: float = DEFAULT_MARGIN_NEG,
) -> torch.Tensor:
    """L_HC of one pair of views with the samples already drawn (the module docstring's formula).

    features_a (N_a, F), features_b (N_b, F); pairs (P, 2) int64 rows (i in a, j in b), P >= 1;
    negatives_a (|N|,) indices into a, negatives_b (|N|,) indices into b. Returns a scalar.
    """
    if pairs.ndim != 2 or pairs.shape[1] != 2 or len(pairs) == 0:
        raise ValueError(f"pairs must be a non-empty (P, 2) index tensor, got shape {tuple(pairs.shape)}")
    i, j = pairs[:, 0], pairs[:, 1]
    f_i, f_j = features_a[i], features_b[j]  # (P, F)
    positive = torch.relu(_euclidean(f_i, f_j) - margin_pos).square() / len(pairs)

    def hardest_negative_term(anchors, anchor_match, other_features, other_negatives):
        # anchors (P, F) against the other view's negatives (|N|, F); a negative that is the
        # anchor's own match is no negative and is pushed out of the min with +inf.
        distances = _euclidean(anchors[:, None, :], other_features[other_negatives][None, :, :])  # (P, |N|)
        is_true_match = other_negatives[None, :] == anchor_match[:, None]
        hardest = distances.masked_fill(is_true_match, float("inf")).min(dim=1).values
        # relu(m_n - inf) = 0: a pair whose every negative is its match contributes nothing.
        return torch.relu(margin_neg - hardest).square() / (2 * len(other_negatives))

    negative_i = hardest_negative_term(f_i, j, features_b, negatives_b)
    negative_j = hardest_negative_term(f_j, i, features_a, negatives_a)
    return (positive + negative_i + negative_j).sum()


def _as_match_list(matches: torch.Tensor | Sequence[torch.Tensor], batch: int) -> list[torch.Tensor]:
    if isinstance(matches, torch.Tensor):
        if matches.ndim == 2 and batch == 1:
            matches = matches[None]
        if matches.ndim != 3 or matches.shape[0] != batch or matches.shape[2] != 2:
            raise ValueError(
                f"matches must be (B, K, 2) or a list of B (K_b, 2) tensors, got {tuple(matches.shape)}"
            )
        return list(matches)
    matches = list(matches)
    if len(matches) != batch:
        raise ValueError(f"got {len(matches)} match tensors for a batch of {batch}")
    return matches


def hardest_contrastive_loss(
    features_a: torch.Tensor,
    features_b: torch.Tensor,
    matches: torch.Tensor | Sequence[torch.Tensor],
    num_pairs: int = DEFAULT_NUM_PAIRS,
    num_negatives: int = DEFAULT_NUM_NEGATIVES,
    margin_pos: float = DEFAULT_MARGIN_POS,
    margin_neg: float = DEFAULT_MARGIN_NEG,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """The paper's hardest-contrastive loss, batched (interpretation in the module docstring).

    features_a (B, N_a, F), features_b (B, N_b, F): per-point features of the two views.
    matches: (B, K, 2) int64, or a list of B (K_b, 2) tensors (K may differ per item), rows
    (index in a, index in b) of corresponding points. Per item, min(num_pairs, K_b) distinct
    matches are drawn without replacement, and min(num_negatives, N) distinct random points per
    view, using `generator` (a CPU torch.Generator; None: the global RNG). Items without matches
    are skipped; if no item has any, the loss is a differentiable 0.
    """
    if features_a.ndim != 3 or features_b.ndim != 3 or features_a.shape[0] != features_b.shape[0]:
        raise ValueError(
            f"features must be (B, N, F) with equal B, got {tuple(features_a.shape)}, {tuple(features_b.shape)}"
        )
    batch = features_a.shape[0]
    per_item = []
    for b, item_matches in enumerate(_as_match_list(matches, batch)):
        if len(item_matches) == 0:
            continue
        item_matches = item_matches.to("cpu", torch.int64)
        chosen = torch.randperm(len(item_matches), generator=generator)[:num_pairs]
        negatives_a = torch.randperm(features_a.shape[1], generator=generator)[:num_negatives]
        negatives_b = torch.randperm(features_b.shape[1], generator=generator)[:num_negatives]
        device = features_a.device
        per_item.append(
            hardest_contrastive_loss_from_samples(
                features_a[b],
                features_b[b],
                item_matches[chosen].to(device),
                negatives_a.to(device),
                negatives_b.to(device),
                margin_pos,
                margin_neg,
            )
        )
    if not per_item:
        return (features_a.sum() + features_b.sum()) * 0.0
    return torch.stack(per_item).mean()


def heatmap_mse_loss(scores: torch.Tensor, heatmap: torch.Tensor) -> torch.Tensor:
    """Mean squared error between per-point scores (B, N) in [0, 1] and target heatmaps (B, N),
    averaged over every point of the batch."""
    if scores.shape != heatmap.shape:
        raise ValueError(f"scores {tuple(scores.shape)} and heatmap {tuple(heatmap.shape)} differ in shape")
    return (scores - heatmap.to(scores.dtype)).square().mean()


def finetune_loss(
    mse: torch.Tensor,
    hardest_contrastive: torch.Tensor | None = None,
    hc_weight: float = HC_WEIGHT,
    mse_weight: float = MSE_WEIGHT,
) -> torch.Tensor:
    """The paper's fine-tuning objective 3·L_HC + 1·L_MSE; MSE alone when no view pairs exist
    (hardest_contrastive=None, e.g. the no-pre-training ablations or `--no-contrastive`)."""
    total = mse_weight * mse
    if hardest_contrastive is not None:
        total = total + hc_weight * hardest_contrastive
    return total
