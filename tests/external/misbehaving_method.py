#!/usr/bin/env python3
"""A subprocess method (docs/external-methods.md) that misbehaves at one pair, for tests/external_methods.sh.

Parameters: mode = hang | die | garbage | nonrigid | none, at = the target frame of the pair that
misbehaves. Every other pair answers the identity, so only that pair may fail.
"""
import json
import os
import sys
import time

out = os.fdopen(os.dup(1), "w")  # the protocol's channel; anything else printed goes to stderr
os.dup2(2, 1)
params = {"mode": "none", "at": "2"}


def reply(obj):
    out.write(json.dumps(obj) + "\n")
    out.flush()


IDENTITY = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]
for line in sys.stdin:
    req = json.loads(line)
    op = req["op"]
    if op == "describe":
        reply({"ok": True, "protocol": 1, "name": "misbehaving", "summary": "test child", "paper": "none",
               "params": [{"name": "mode", "type": "string", "default": "none", "help": "how to misbehave",
                           "choices": ["none", "hang", "die", "garbage", "nonrigid"], "tuned_on": "design"},
                          {"name": "at", "type": "int", "default": "2", "help": "target frame of the bad pair",
                           "lo": 0, "tuned_on": "design"}]})
    elif op == "create":
        params.update(req["params"])
        reply({"ok": True, "sequential": False, "global": False})
    elif op in ("begin_sequence", "prepare"):
        reply({"ok": True, "keypoints": 1} if op == "prepare" else {"ok": True})
    elif op == "register_pair":
        bad = req["target"] == int(params["at"])
        mode = params["mode"] if bad else "none"
        if mode == "hang":
            time.sleep(3600)
        elif mode == "die":
            os._exit(7)
        elif mode == "garbage":
            out.write("this is not json\n")
            out.flush()
        elif mode == "nonrigid":
            reply({"ok": True, "T": [2.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]})
        else:
            reply({"ok": True, "T": IDENTITY, "matches": 0, "inliers": 0})
    else:
        reply({"ok": False, "error": "unknown op " + op})
