#!/usr/bin/env python3
"""Open3D's RGB-D odometry as a method outside the tree, in Python, through rgbd-bench's subprocess
protocol (docs/external-methods.md):

    rgbd-bench run --method "exec:python3 examples/python_open3d/rgbd_odometry.py" --dataset ...

The settings are those of the built-in `open3d_rgbd_odometry` baseline (algorithms/baselines/
open3d_baselines.cpp): Open3D's OdometryOption defaults, the hybrid Jacobian, identity (or constant-
velocity) start, the frame as grey intensity in [0, 1] and depth in metres, 0 beyond max_depth. Debian's
python3-open3d 0.16.1 wraps the same library as the C++ baseline, so its trajectory must equal the
baseline's (tests/external_methods_python.sh checks it to 1e-6 m).
"""
import json
import os
import sys
import time

import numpy as np
import open3d as o3d

PROTOCOL = os.fdopen(os.dup(1), "w")  # the protocol's channel: Open3D prints on stdout, so fd 1 -> stderr
os.dup2(2, 1)
o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

PARAMS = [
    {"name": "jacobian", "type": "string", "default": "hybrid", "choices": ["hybrid", "color"],
     "help": "RGBDOdometryJacobianFromHybridTerm or ...FromColorTerm", "tuned_on": "library default"},
    {"name": "iterations", "type": "list", "default": "20,10,5", "lo": 0,
     "help": "iterations per pyramid level, coarse to fine (OdometryOption's default)", "tuned_on": "library default"},
    {"name": "depth_diff_max", "type": "double", "default": "0.03", "lo": 0, "lo_open": True,
     "help": "m; larger depth jumps are not correspondences (default)", "tuned_on": "library default"},
    {"name": "max_depth", "type": "double", "default": "4", "lo": 0, "lo_open": True,
     "help": "m (OdometryOption's default)", "tuned_on": "library default"},
    {"name": "prior", "type": "string", "default": "identity", "choices": ["identity", "constant_velocity"],
     "help": "start between consecutive frames: identity, or the previous pair's motion (sequential)",
     "tuned_on": "design"},
]


def reply(obj):
    PROTOCOL.write(json.dumps(obj) + "\n")
    PROTOCOL.flush()


def read_image(desc):
    """A frame file of the protocol: raw rows, bgr8 (uint8 x 3) or depth_f32 (float32 metres)."""
    dtype, channels = (np.uint8, 3) if desc["type"] == "bgr8" else (np.float32, 1)
    data = np.fromfile(desc["path"], dtype=dtype)
    return data.reshape(desc["height"], desc["width"], channels) if channels > 1 else data.reshape(desc["height"], desc["width"])


def grey_intensity(bgr):
    """OpenCV 4's BGR2GRAY for 8-bit images (fixed point: 0.299 R + 0.587 G + 0.114 B in 15-bit
    coefficients, rounded), then x 1/255 in float: the C++ baseline's conversion, bit for bit."""
    b, g, r = (bgr[..., i].astype(np.int32) for i in range(3))
    grey = (b * 3735 + g * 19235 + r * 9798 + (1 << 14)) >> 15
    return grey.astype(np.float32) * np.float32(1.0 / 255.0)


class Method:
    def __init__(self, params):
        self.jacobian = (o3d.pipelines.odometry.RGBDOdometryJacobianFromColorTerm() if params["jacobian"] == "color"
                         else o3d.pipelines.odometry.RGBDOdometryJacobianFromHybridTerm())
        self.iterations = [int(float(x)) for x in params["iterations"].split(",")]
        self.depth_diff_max = float(params["depth_diff_max"])
        self.max_depth = float(params["max_depth"])
        self.constant_velocity = params["prior"] == "constant_velocity"
        self.frames = {}
        self.intrinsic = None

    def begin_sequence(self, req):
        k = req["intrinsics"]
        self.intrinsic = o3d.camera.PinholeCameraIntrinsic(k["width"], k["height"], k["fx"], k["fy"], k["cx"], k["cy"])
        self.frames = {}

    def prepare(self, req):
        start = time.perf_counter()
        depth = read_image(req["depth"]).copy()
        depth[~(np.isfinite(depth) & (depth > 0) & (depth <= self.max_depth))] = 0
        rgbd = o3d.geometry.RGBDImage()
        rgbd.color = o3d.geometry.Image(np.ascontiguousarray(grey_intensity(read_image(req["colour"]))))
        rgbd.depth = o3d.geometry.Image(np.ascontiguousarray(depth))
        self.frames[req["frame"]] = rgbd
        return {"ok": True, "keypoints": int(np.count_nonzero(depth)),
                "times": {"convert": (time.perf_counter() - start) * 1000}}

    def register_pair(self, req):
        start = time.perf_counter()
        init = np.eye(4)
        if req.get("initial_guess"):
            init = np.array(req["initial_guess"], dtype=np.float64).reshape(4, 4)
        elif self.constant_velocity and req.get("previous") and req["previous"]["ok"]:
            init = np.array(req["previous"]["T"], dtype=np.float64).reshape(4, 4)
        option = o3d.pipelines.odometry.OdometryOption(o3d.utility.IntVector(self.iterations), self.depth_diff_max,
                                                       0.0, self.max_depth)
        # Open3D returns the motion that maps the source's points onto the target: T_target_source.
        ok, T, info = o3d.pipelines.odometry.compute_rgbd_odometry(
            self.frames[req["source"]], self.frames[req["target"]], self.intrinsic, init, self.jacobian, option)
        times = {"odometry": (time.perf_counter() - start) * 1000}
        if not ok:
            return {"ok": False, "failure": "Open3D odometry reported failure", "times": times}
        return {"ok": True, "T": [float(x) for x in np.asarray(T).reshape(16)], "inliers": int(info[5, 5]),
                "times": times}


def main():
    method = None
    for line in sys.stdin:
        req = json.loads(line)
        op = req["op"]
        try:
            if op == "describe":
                reply({"ok": True, "protocol": 1, "name": "python_open3d_rgbd_odometry",
                       "summary": "Open3D RGB-D odometry from Python (examples/python_open3d)",
                       "paper": "Steinbruecker et al. 2011; open3d.pipelines.odometry (0.16)", "params": PARAMS})
            elif op == "create":
                method = Method(req["params"])
                reply({"ok": True, "sequential": method.constant_velocity, "global": False})
            elif op == "begin_sequence":
                method.begin_sequence(req)
                reply({"ok": True})
            elif op == "prepare":
                reply(method.prepare(req))
            elif op == "register_pair":
                reply(method.register_pair(req))
            else:
                reply({"ok": False, "error": "unknown op " + op})
        except Exception as e:  # one request fails, with its reason; the next one goes on
            reply({"ok": False, "error": f"{type(e).__name__}: {e}"})


if __name__ == "__main__":
    main()
