"""The marks that flag tune-split data in every table the scripts write, worded as the harness's own tables
word them (harness/results/splits.hpp, split_mark): experiments/splits.yaml names the frames the defaults were
chosen on; numbers measured there (†), or partly there (‡, mixed), are fitted and never decide a verdict. The
split itself is the harness's (runs.csv `split`); this only prints its mark."""

DAGGER = "†"
NOTE = ("† measured on the tune split (experiments/splits.yaml): defaults were chosen on these frames, so these "
        "numbers are fitted; the test split's are the ones that generalise.")
MIXED_NOTE = ("‡ mixed: frames from both the tune and the test split (experiments/splits.yaml), so these numbers "
              "are partly fitted.")
MARKS = {"tune": DAGGER, "mixed": "‡"}


def mark(name, split):
    """The name, followed by the mark of its split (tune †, mixed ‡)."""
    return f"{name} {MARKS[split]}" if split in MARKS else name
