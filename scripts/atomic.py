"""One atomic text write for the scripts: a temporary file beside the target, then a rename, so an
interrupted script never leaves a half-written table (the brief's rule for every results file)."""
import os
import tempfile


def write_atomic(path, text):
    """Writes `text` (str, or bytes) to `path` atomically, creating its folder if needed."""
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp_")
    mask = os.umask(0)  # mkstemp makes the file 0600; give it the mode open() would have
    os.umask(mask)
    try:
        os.chmod(tmp, 0o666 & ~mask)
        with os.fdopen(fd, "wb" if isinstance(text, bytes) else "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
