# Paper 004 (harris_surf_constrained) over whole sequences: ATE and RPE with and without the
# pose graph of sec. 6, on TUM fr1/xyz (every frame) and a synthetic hand-held sequence, ms per stage,
# Then `rgbd-bench cloud-error results/paper004_sequences` measures the paper's sec. 7.2 cloud error
# (cloud_error.md): every depth point placed with the estimated and with the true pose.
name: paper004_sequences
seed: 4
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz, data: tum_fr1_xyz}
  - {name: synthetic, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 3}}
methods:
  - {method: harris_surf_constrained, label: harris_surf_constrained_graph}
  - {method: harris_surf_constrained, label: harris_surf_constrained_odometry, params: {graph: false}}
profiles:   # scripts/reproduce.py --quick
  quick: {max_frames: 60}
