"""What the command-line tests share: how a test that collects its failures ends."""


def verdict(failures, failed, passed):
    """Prints `failed` (with {n}, how many) when there are failures, else `passed`; the exit code."""
    if failures:
        print(failed.format(n=len(failures)))
        return 1
    print(passed)
    return 0
