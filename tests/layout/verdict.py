"""What every layout check ends with: its problems, one per line, then one line saying how it went."""


def verdict(problems, failed, passed):
    """Prints `problems` and `failed` (with {n}, their number) or `passed`; returns the exit code."""
    for p in problems:
        print(p)
    print(failed.format(n=len(problems)) if problems else passed)
    return 1 if problems else 0
