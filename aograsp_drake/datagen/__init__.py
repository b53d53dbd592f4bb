"""Actionable-grasp dataset generator (our AO-Grasp Dataset): grasp sampling, floating-gripper
labels, Drake-rendered partial clouds with pseudo-ground-truth heatmaps, shards + manifest,
a lazy PyTorch Dataset. See README.md. Light to import: no pydrake, no torch here."""

# Bump when a change alters what the generator writes (shards carry it; the manifest too).
# 2: heatmaps normalised by the labels within r (heatmap.py); `relabel` upgrades version-1 data.
DATAGEN_VERSION = "2"
