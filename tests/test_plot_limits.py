#!/usr/bin/env python3
"""scripts/plot_results.py keeps plots readable: with one diverged trajectory among readable
ones, the trajectory plot's axes stay within the ground truth's extent plus the margin, and the diverged
method is named; with more than six methods the plot becomes small multiples and the error-over-time plot
shows the best six. Prints PASS."""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import plot_results  # noqa: E402


def write_folder(root, methods):
    os.makedirs(os.path.join(root, "plots"))
    with open(os.path.join(root, "runs.csv"), "w") as f:
        f.write("method,method_key,dataset,threads,repeat,status,frames,total_s\n")
        for m, key, _ in methods:
            f.write(f"{m},{key},room,1,0,ok,40,1.0\n")
    # What the harness writes for the plots: the aligned positions and each run's ATE RMSE (here the test's own).
    with open(os.path.join(root, "plots", "trajectory_errors.csv"), "w") as f, \
            open(os.path.join(root, "plots", "trajectory_ate.csv"), "w") as ates:
        f.write("method,dataset,stamp,t_s,gt_x,gt_y,gt_z,est_x,est_y,est_z,err_m\n")
        ates.write("method,dataset,ate_rmse_m\n")
        for m, _, offset in methods:
            errors = []
            for k in range(40):  # the truth: a 1 m x 0.5 m ellipse in x-z
                g = (0.5 * math.cos(k / 40 * 2 * math.pi), 0.0, 0.25 * math.sin(k / 40 * 2 * math.pi))
                e = (g[0] + offset(k), g[1], g[2] + 0.5 * offset(k))
                err = math.dist(g, e)
                errors.append(err)
                f.write(f"{m},room,{k / 30:.6f},{k / 30:.4f},{g[0]},{g[1]},{g[2]},{e[0]},{e[1]},{e[2]},{err}\n")
            ates.write(f"{m},room,{math.sqrt(sum(x * x for x in errors) / len(errors))}\n")


def check(methods, diverged):
    plot_results.LIMITS.clear()
    plot_results.DIVERGED.clear()
    with tempfile.TemporaryDirectory() as root:
        write_folder(root, methods)
        plot_results.main(root)
        for name in ("trajectory_room", "ate_time_room"):
            assert os.path.exists(os.path.join(root, "plots", name + ".png")), name
    (x0, x1), (y0, y1) = plot_results.LIMITS["trajectory_room"]
    # ground truth: x in [-0.5, 0.5], z in [-0.25, 0.25]; margin a quarter of the 1 m extent
    half = 0.5 + 0.25
    assert x0 >= -half - 1e-9 and x1 <= half + 1e-9, (x0, x1)
    assert y0 >= -half - 1e-9 and y1 <= half + 1e-9, (y0, y1)
    assert plot_results.DIVERGED["trajectory_room"] == diverged, plot_results.DIVERGED


def main():
    readable = [(f"paper_{i}", "sift_projection", (lambda i: lambda k: 0.002 * i * math.sin(k))(i)) for i in range(3)]
    diverged = [("open3d_icp_point_to_plane", "open3d_icp_point_to_plane", lambda k: 0.1 * k)]  # 4 m at the end
    check(readable + diverged, ["open3d_icp_point_to_plane"])
    assert plot_results.leaves([0, 4.0], [0, 0], ((-0.75, 0.75), (-0.75, 0.75)))
    assert not plot_results.leaves([0, 0.7], [0, -0.7], ((-0.75, 0.75), (-0.75, 0.75)))
    many = readable + diverged + [(f"pcl_{i}", "pcl_gicp", (lambda i: lambda k: 0.003 * i)(i)) for i in range(4)]
    check(many, ["open3d_icp_point_to_plane"])  # eight methods: small multiples, the same window on each
    st = plot_results.styles(["a", "b"], {"a": "sift_projection", "b": "pcl_gicp"})
    assert st["a"]["ls"] == "-" and st["b"]["ls"] == "--" and st["a"]["color"] != st["b"]["color"]
    print("PASS")


if __name__ == "__main__":
    main()
