# Tuning sweep (issue 21, docs/adding-a-method.md): surf_ndt's NDT cell size on the tune split only
# (experiments/splits.yaml). Each method entry is one value, labelled KEY@PARAM=VALUE; the other NDT
# values stay at their defaults. Run and choose:
#   build/rgbd-bench run experiments/tuning/surf_ndt.yaml --output results/tuning/surf_ndt
#   /usr/bin/python3 scripts/tuning_report.py results/tuning/surf_ndt    # -> tuning.md, plots/tuning_*.png
name: tuning_surf_ndt
seed: 1
threads: [2]
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_tune_stride5, data: tum_fr1_xyz, frames: "0:120", stride: 5}
  - name: synthetic_tune_handheld
    synthetic: {scene: room-7x10, trajectory: handheld, frames: 60, seed: 2}
methods:
  - {method: surf_ndt, label: "surf_ndt@ndt_resolution=0.1", params: {ndt_resolution: 0.1}}
  - {method: surf_ndt, label: "surf_ndt@ndt_resolution=0.15", params: {ndt_resolution: 0.15}}
  - {method: surf_ndt, label: "surf_ndt@ndt_resolution=0.2", params: {ndt_resolution: 0.2}}
  - {method: surf_ndt, label: "surf_ndt@ndt_resolution=0.3", params: {ndt_resolution: 0.3}}
  - {method: surf_ndt, label: "surf_ndt@ndt_step_size=0.01", params: {ndt_step_size: 0.01}}
  - {method: surf_ndt, label: "surf_ndt@ndt_step_size=0.02", params: {ndt_step_size: 0.02}}
  - {method: surf_ndt, label: "surf_ndt@ndt_step_size=0.05", params: {ndt_step_size: 0.05}}
  - {method: surf_ndt, label: "surf_ndt@ndt_step_size=0.1", params: {ndt_step_size: 0.1}}
  - {method: surf_ndt, label: "surf_ndt@ndt_epsilon=0.0001", params: {ndt_epsilon: 0.0001}}
  - {method: surf_ndt, label: "surf_ndt@ndt_epsilon=1e-05", params: {ndt_epsilon: 1e-05}}
  - {method: surf_ndt, label: "surf_ndt@ndt_epsilon=1e-06", params: {ndt_epsilon: 1e-06}}
