"""The point predictor as it was before the speed work of issue 20, importable beside today's.

`load_baseline()` writes `pointnet2_kernels.py`, `pointnet2_ops.py` and `pointscore_net.py` of
commit BASELINE_COMMIT (read with `git show`, so it needs the repository's history) into a
package under the cache, with the imports between them made relative, and imports it. Today's
state dicts load into its `PointScoreNet`, so the benchmark times old and new on the same
weights and clouds in one run. The files are written once and kept, so Numba's on-disk cache
of the old kernels (keyed by file path and modification time) survives between runs.
"""

import importlib
import subprocess
import sys
from pathlib import Path
from types import ModuleType

from aograsp_drake.paths import cache_dir

BASELINE_COMMIT = "5099bf8"  # main when issue 20 measured the predictor
_MODULES = ("pointnet2_kernels", "pointnet2_ops", "pointscore_net")


def load_baseline(repo_root: Path, commit: str = BASELINE_COMMIT) -> ModuleType:
    """The `pointscore_net` module of `commit`. Raises RuntimeError when git cannot supply it."""
    root = cache_dir("benchmark_baseline")
    package_name = f"aograsp_predictor_{commit}"
    package = root / package_name
    if not (package / "pointscore_net.py").is_file():
        package.mkdir(parents=True, exist_ok=True)
        for name in _MODULES:
            shown = subprocess.run(
                ["git", "show", f"{commit}:aograsp_drake/learning/{name}.py"],
                cwd=repo_root,
                capture_output=True,
                text=True,
            )
            if shown.returncode != 0:
                raise RuntimeError(f"git show {commit}: {shown.stderr.strip()}")
            text = shown.stdout
            for other in _MODULES:
                text = text.replace(f"from aograsp_drake.learning import {other}", f"from . import {other}")
            (package / f"{name}.py").write_text(text)
        (package / "__init__.py").write_text("")
    if str(root) not in sys.path:
        sys.path.insert(0, str(root))
    return importlib.import_module(f"{package_name}.pointscore_net")
