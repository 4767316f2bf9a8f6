"""The dagger that marks tune-split data in every table the scripts write, worded as the harness's own
tables word it (harness/report/report.cpp): experiments/splits.yaml names the frames the defaults were
chosen on; numbers measured there are fitted and never decide a verdict."""

DAGGER = "†"
NOTE = ("† measured on the tune split (experiments/splits.yaml): defaults were chosen on these frames, so these "
        "numbers are fitted; the test split's are the ones that generalise.")


def mark(name, split):
    """The name, followed by the dagger when its split is tune."""
    return f"{name} {DAGGER}" if split == "tune" else name
