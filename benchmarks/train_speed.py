"""Training speed of the AO-Grasp point predictor: samples/s of forward + backward + Adam step.

    python benchmarks/train_speed.py [--batch-size 16] [--num-points 4096] [--steps 2]
                                     [--threads N] [--device cpu|cuda] [--pairs]

Synthetic box-like clouds, randomly initialised weights in training mode (speed does not depend
on them), one untimed warm-up step, then `--steps` timed steps. Reports the wall-clock rate and
the rate per CPU-second of this process (all threads summed; the steadier number on a shared
machine), plus what that means for planning: seconds per step and samples per hour.
`--pairs` times view pairs through the Siamese network (pre-training, and fine-tuning with the
contrastive term): each sample is then two clouds.
"""

import argparse
import os

import torch

from aograsp_drake.learning.train import measure_training_speed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch-size", type=int, default=16)
    parser.add_argument("--num-points", type=int, default=4096)
    parser.add_argument("--steps", type=int, default=2)
    parser.add_argument("--threads", type=int, default=len(os.sched_getaffinity(0)))
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--pairs", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    speed = measure_training_speed(
        args.batch_size, args.num_points, args.steps, args.device, pairs=args.pairs
    )
    what = "view pairs" if args.pairs else "clouds"
    print(
        f"device {args.device}, {torch.get_num_threads()} threads, batch {args.batch_size} {what} of "
        f"{args.num_points} points, {args.steps} timed steps"
    )
    print(
        f"  {speed['samples_per_s']:.3f} samples/s wall  ({speed['seconds_per_step']:.1f} s per step, "
        f"{3600 * speed['samples_per_s']:.0f} samples per hour)"
    )
    print(f"  {speed['samples_per_cpu_s']:.3f} samples per CPU-second")


if __name__ == "__main__":
    main()
