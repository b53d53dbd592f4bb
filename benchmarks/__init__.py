"""Speed benchmarks; `python -m benchmarks` runs them all into one table (see README.md)."""
