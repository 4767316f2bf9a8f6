"""The harness's statistics (harness/metrics, C++) for the scripts, so that no script computes one of its
own: one `rgbd-bench stats` process per script, asked one JSON line per question (apps/cli/commands/stats.cpp).

  median(values), mean(values), rmse(values), quantile(values, q)   -> float, or None where it has no value
  growth_exponent(x, y)                                     -> b of y = a x^b (least squares in logs), or None
  mean_interval(values, seed=1, resamples=10000)            -> (mean, lo, hi): the percentile bootstrap over units
  wilson(k, n), rate_difference(k1, n1, k2, n2), poisson(events, exposure)   -> (value, lo, hi)

None in, None out: values that are None are dropped before asking. The binary is build/rgbd-bench beside
this folder, or $RGBD_BENCH (a script's --rgbd-bench sets it with use()).
"""
import atexit
import json
import math
import os
import subprocess

_binary = os.environ.get("RGBD_BENCH") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build",
                                                        "rgbd-bench")
_server = None


def use(binary):
    """Ask this rgbd-bench binary from now on (a process already started for another one is ended)."""
    global _binary, _server
    if _server is not None and binary != _binary:
        _server.stdin.close()
        _server.wait()
        _server = None
    _binary = binary


def binary():
    """The rgbd-bench binary the statistics come from (for a script that runs its other commands too)."""
    return _binary


def _ask(request):
    global _server
    if _server is None:
        if not os.access(_binary, os.X_OK):
            raise SystemExit(f"{_binary}: not built (the statistics are the harness's: build it with scripts/build.sh, "
                             "or set RGBD_BENCH)")
        _server = subprocess.Popen([_binary, "stats"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        atexit.register(_server.stdin.close)
    _server.stdin.write(json.dumps(request) + "\n")
    _server.stdin.flush()
    line = _server.stdout.readline()
    if not line:  # the process ended: its own message went to stderr
        raise SystemExit(f"{_binary} stats ended (exit {_server.wait()}) without answering {request}")
    answer = json.loads(line)
    if "error" in answer:
        raise ValueError(f"rgbd-bench stats: {answer['error']} (request {request})")
    return answer


def _finite(values):
    out = []
    for v in values:
        if v is None:
            continue
        v = float(v)
        if not math.isfinite(v):
            raise ValueError(f"a statistic of a non-finite value ({v}): drop it, or say why it is there")
        out.append(v)
    return out


def median(values):
    return _ask({"statistic": "median", "values": _finite(values)})["value"]


def mean(values):
    return _ask({"statistic": "mean", "values": _finite(values)})["value"]


def rmse(values):
    return _ask({"statistic": "rmse", "values": _finite(values)})["value"]


def quantile(values, q):
    return _ask({"statistic": "quantile", "values": _finite(values), "q": q})["value"]


def growth_exponent(x, y):
    return _ask({"statistic": "growth_exponent", "x": _finite(x), "y": _finite(y)})["value"]


def _triple(answer):
    return answer["value"], answer["lo"], answer["hi"]


def mean_interval(values, seed=1, resamples=10000):
    return _triple(_ask({"statistic": "mean_interval", "values": _finite(values), "seed": seed, "resamples": resamples}))


def wilson(k, n):
    return _triple(_ask({"statistic": "wilson", "k": int(k), "n": int(n)}))


def rate_difference(k1, n1, k2, n2):
    return _triple(_ask({"statistic": "rate_difference", "k1": int(k1), "n1": int(n1), "k2": int(k2), "n2": int(n2)}))


def poisson(events, exposure):
    return _triple(_ask({"statistic": "poisson", "events": int(events), "exposure": float(exposure)}))
