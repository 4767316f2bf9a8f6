# Methods from outside this tree beside a paper method and the library baseline they wrap, on the test
# split of fr1/xyz (docs/external-methods.md): an out-of-tree C++ plug-in (examples/plugin_icp, built
# against the installed package) and a Python method through the subprocess protocol
# (examples/python_open3d, Open3D's RGB-D odometry, which must equal open3d_rgbd_odometry). From the
# repository root:
#   cmake --install build --prefix /tmp/rgbd
#   cmake -S examples/plugin_icp -B build-icp -DCMAKE_PREFIX_PATH=/tmp/rgbd && cmake --build build-icp
#   /tmp/rgbd/bin/rgbd-bench run experiments/external_methods.yaml
#   /tmp/rgbd/bin/rgbd-bench leaderboard results/external_methods
name: external_methods
seed: 1
threads: [1, 2]
repeats: 3
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - name: fr1_xyz_test
    data: tum_fr1_xyz
    frames: "120:240"
methods:
  - method: harris_surf_constrained
  - {method: plugin, path: build-icp/libplugin_icp.so, label: plugin_point_to_plane_icp}
  - {method: exec, command: [/usr/bin/python3, examples/python_open3d/rgbd_odometry.py], label: python_open3d_rgbd_odometry}  # Debian's python3-open3d
  - method: open3d_rgbd_odometry
