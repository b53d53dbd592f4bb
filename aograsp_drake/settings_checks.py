"""Range checks for a settings dataclass (the scenario's `proposals:`, `planner:`, `controller:`).

Each problem names its field and the value it got, so the scenario loader can prefix the
section and a user sees which row to mend; a value that is NaN fails every check, and None
(an optional setting left unset) passes them all. No pydrake.
"""


def range_problems(
    settings,
    positive: tuple[str, ...] = (),
    non_negative: tuple[str, ...] = (),
    at_least: dict[str, float] | None = None,
    within: dict[str, tuple[float, float]] | None = None,
) -> list[str]:
    """The fields of `settings` outside their range: `positive` must be > 0, `non_negative`
    >= 0, `at_least` maps a field to its minimum, `within` to its closed [low, high]."""
    problems = []
    for name in positive:
        value = getattr(settings, name)
        if value is not None and not value > 0:
            problems.append(f"{name}: must be > 0, got {value}")
    for name in non_negative:
        value = getattr(settings, name)
        if value is not None and not value >= 0:
            problems.append(f"{name}: must be >= 0, got {value}")
    for name, low in (at_least or {}).items():
        value = getattr(settings, name)
        if value is not None and not value >= low:
            problems.append(f"{name}: must be >= {low:g}, got {value}")
    for name, (low, high) in (within or {}).items():
        value = getattr(settings, name)
        if value is not None and not low <= value <= high:
            problems.append(f"{name}: must be within [{low:g}, {high:g}], got {value}")
    return problems
