"""Hand-computed checks of the AO-Grasp training losses (aograsp_drake/learning/losses.py).

Formula (per item): sum over pairs (i, j) of
    relu(||f_i - f'_j|| - m_p)^2 / |Z|
  + relu(m_n - min_{k in N_b, k != j} ||f_i - f'_k||)^2 / (2 |N_b|)
  + relu(m_n - min_{k in N_a, k != i} ||f'_j - f_k||)^2 / (2 |N_a|)
with m_p = 0.1, m_n = 1.4. The tests use num_pairs >= K and num_negatives >= N, so every match
is a pair and every point a negative: the result then does not depend on the random draws.
Features are 2-D or 3-D (the loss does not care about the feature width).
"""

import math

import pytest
import torch

from aograsp_drake.learning.losses import (
    finetune_loss,
    hardest_contrastive_loss,
    hardest_contrastive_loss_from_samples,
    heatmap_mse_loss,
)

ALL = 1000  # num_pairs / num_negatives larger than any test set: take everything


def hc(features_a, features_b, matches, **kwargs):
    kwargs.setdefault("num_pairs", ALL)
    kwargs.setdefault("num_negatives", ALL)
    return float(
        hardest_contrastive_loss(
            torch.tensor([features_a], dtype=torch.float64),
            torch.tensor([features_b], dtype=torch.float64),
            torch.tensor([matches], dtype=torch.int64),
            **kwargs,
        )
    )


def test_feature_set_1_positive_margin_edge_and_true_match_excluded():
    a = [[0.0, 0.0], [1.0, 0.0]]
    b = [[0.0, 0.1], [1.0, 0.5]]
    # |Z| = 2 pairs, |N_a| = |N_b| = 2 negatives (all points).
    # Pair (0, 0): ||a0 - b0|| = 0.1 = m_p exactly -> positive term 0.
    #   a0 vs negatives of b without b0: only b1, ||(0,0)-(1,0.5)|| = sqrt(1.25) -> (1.4 - sqrt 1.25)^2 / 4
    #   b0 vs negatives of a without a0: only a1, ||(0,0.1)-(1,0)|| = sqrt(1.01) -> (1.4 - sqrt 1.01)^2 / 4
    # Pair (1, 1): ||a1 - b1|| = 0.5 -> (0.5 - 0.1)^2 / 2 = 0.08
    #   a1 vs b0: sqrt(1.01); b1 vs a0: sqrt(1.25) (same two terms again)
    expected = 0.0 + 0.08 + 2 * (1.4 - math.sqrt(1.25)) ** 2 / 4 + 2 * (1.4 - math.sqrt(1.01)) ** 2 / 4
    assert hc(a, b, [[0, 0], [1, 1]]) == pytest.approx(expected, rel=1e-9)
    # = 0.08 + 2 * 0.0198762 + 2 * 0.0390088
    assert expected == pytest.approx(0.197770, abs=1e-6)
    # Were the true match not excluded, the hardest negative of a0 would be b0 at distance 0.1
    # and the loss far larger: check the exclusion actually happens.
    not_excluded = 0.08 + 4 * (1.4 - 0.1) ** 2 / 4 + (1.4 - 0.5) ** 2 / 4 * 2
    assert hc(a, b, [[0, 0], [1, 1]]) < not_excluded / 2


def test_feature_set_2_negative_margin_edge_and_hardest_is_the_minimum():
    a = [[0.0, 0.0], [0.0, 5.0]]
    # Pair (0, 0), positive distance 0 -> 0. Negatives of a0 in b (excluding b0): b1 at exactly
    # m_n = 1.4 and b2 at 2.0: min 1.4 -> relu(1.4 - 1.4) = 0. Negative of b0 in a: a1 at 5 -> 0.
    assert hc(a, [[0.0, 0.0], [1.4, 0.0], [0.0, 2.0]], [[0, 0]]) == pytest.approx(0.0, abs=1e-12)
    # Move b2 to distance 0.5: the hardest (minimum) negative is 0.5, not b1 at 1.4 nor a mean.
    # |N_b| = 3 -> (1.4 - 0.5)^2 / (2 * 3) = 0.81 / 6 = 0.135.
    assert hc(a, [[0.0, 0.0], [1.4, 0.0], [0.0, 0.5]], [[0, 0]]) == pytest.approx(0.81 / 6, rel=1e-9)
    # Just inside the margins: positive distance 0.1 + 0.2 and a negative at 1.4 - 0.3.
    # (0.2)^2 / 1 + (0.3)^2 / 6 = 0.04 + 0.015 = 0.055.
    b = [[0.0, 0.3], [1.1, 0.0], [0.0, 9.0]]
    # b1 is 1.1 from a0; b2 is 9 from a0; b0 vs a1: ||(0,0.3) - (0,5)|| = 4.7 > 1.4 -> 0.
    assert hc(a, b, [[0, 0]]) == pytest.approx(0.04 + 0.09 / 6, rel=1e-9)


def test_feature_set_3_batched_sampled_counts_and_empty_items():
    # Item 0 (3-D features): two pairs, each with positive distance 0.6 -> (0.5)^2 / |Z|.
    a0 = [[0.0, 0.0, 0.0], [0.0, 0.0, 3.0], [0.0, 0.0, 3.5]]
    b0 = [[0.6, 0.0, 0.0], [0.0, 0.6, 3.0], [0.0, 0.0, 9.0]]
    # Negatives (all 3 points per view, |N| = 3, denominator 6):
    #  a0 vs {b1, b2}: sqrt(0.36 + 9) = 3.06, 9  -> 0
    #  b0 vs {a1, a2}: sqrt(0.36 + 9) = 3.06, ... -> 0
    #  a1 vs {b0, b2}: 3.06, 6 -> 0;  b1 vs {a0, a2}: 3.06, sqrt(0.36 + 0.25) = 0.781 -> (1.4 - 0.781)^2 / 6
    item0 = 2 * 0.25 / 2 + (1.4 - math.sqrt(0.61)) ** 2 / 6
    features_a = torch.tensor([a0, a0], dtype=torch.float64)
    features_b = torch.tensor([b0, b0], dtype=torch.float64)
    matches = [torch.tensor([[0, 0], [1, 1]]), torch.zeros((0, 2), dtype=torch.int64)]
    loss = hardest_contrastive_loss(features_a, features_b, matches, num_pairs=ALL, num_negatives=ALL)
    # Item 1 has no matches: skipped, so the batch mean is item 0's loss, not half of it.
    assert float(loss) == pytest.approx(item0, rel=1e-9)
    both = hardest_contrastive_loss(
        features_a, features_b, [matches[0], matches[0]], num_pairs=ALL, num_negatives=ALL
    )
    assert float(both) == pytest.approx(item0, rel=1e-9)
    # num_pairs = 1: |Z| is the number *sampled*, so the positive term is 0.25 / 1 whichever
    # pair is drawn (both pairs have the same positive distance).
    a, b = torch.tensor([a0]), torch.tensor([[[0.6, 0, 0], [0, 0.6, 3.0], [0, 0, 30.0]]])
    for seed in range(5):
        generator = torch.Generator().manual_seed(seed)
        value = hardest_contrastive_loss(
            a, b, torch.tensor([[[0, 0], [1, 1]]]), num_pairs=1, num_negatives=ALL, generator=generator
        )
        # a1 is 0.5 from a2 in view a; b1's negatives in a: a0 (3.06), a2 (0.781): pair (1,1)
        # adds the a2 term; pair (0,0) has none.
        assert float(value) in (pytest.approx(0.25), pytest.approx(0.25 + (1.4 - math.sqrt(0.61)) ** 2 / 6))


def test_negative_equal_to_true_match_only_contributes_nothing():
    fa, fb = torch.zeros(2, 2), torch.tensor([[0.0, 0.05], [5.0, 5.0]])
    # The only negative of f_a[0] is b0 = its match (excluded), the only negative of f_b[0] is a0.
    loss = hardest_contrastive_loss_from_samples(
        fa, fb, torch.tensor([[0, 0]]), torch.tensor([0]), torch.tensor([0])
    )
    assert float(loss) == 0.0  # 0.05 < m_p and no valid negative


def test_sampling_is_reproducible_with_a_generator_and_gradients_are_finite():
    torch.manual_seed(0)
    fa = torch.zeros(2, 100, 8, requires_grad=True)  # identical features: distances 0
    fb = torch.zeros(2, 100, 8, requires_grad=True)
    matches = torch.stack([torch.arange(100), torch.arange(100)], dim=1).expand(2, 100, 2)
    values = [
        hardest_contrastive_loss(fa, fb, matches, generator=torch.Generator().manual_seed(3))
        for _ in range(2)
    ]
    assert values[0].item() == values[1].item()
    # All features equal: positive 0, every hardest negative at 0 -> 1.4^2 / 20 per term,
    # two terms per pair, |Z| = 64 of the 100 matches: 64 * 2 * 1.96 / 20 = 12.544 per item.
    # (rel 1e-5: the distance floor sqrt(1e-12) = 1e-6 shaves 2.8e-6 off each 1.96)
    assert values[0].item() == pytest.approx(64 * 2 * 1.96 / 20, rel=1e-5)
    values[0].backward()
    assert torch.isfinite(fa.grad).all() and torch.isfinite(fb.grad).all()


def test_heatmap_mse_and_finetune_combination():
    scores = torch.tensor([[0.5, 1.0], [0.0, 0.25]])
    heatmap = torch.tensor([[0.0, 1.0], [1.0, 0.25]])
    # ((0.5)^2 + 0 + 1^2 + 0) / 4 = 1.25 / 4 = 0.3125
    mse = heatmap_mse_loss(scores, heatmap)
    assert float(mse) == pytest.approx(0.3125)
    assert float(finetune_loss(mse, torch.tensor(0.2))) == pytest.approx(3 * 0.2 + 0.3125)
    assert float(finetune_loss(mse)) == pytest.approx(0.3125)
    with pytest.raises(ValueError):
        heatmap_mse_loss(scores, heatmap[:, :1])
