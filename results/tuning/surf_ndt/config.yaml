# Tuning sweep (docs/adding-a-method.md): surf_ndt's NDT cell size on the tune split only
# (experiments/splits.yaml). Each sweep expands to one entry per value, labelled KEY@PARAM=VALUE, the parameter and
# value in runs.csv's sweep columns; the other NDT values stay at their defaults. Run and choose:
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
  - {method: surf_ndt, sweep: {parameter: ndt_resolution, values: [0.1, 0.15, 0.2, 0.3]}}
  - {method: surf_ndt, sweep: {parameter: ndt_step_size, values: [0.01, 0.02, 0.05, 0.1]}}
  - {method: surf_ndt, sweep: {parameter: ndt_epsilon, values: [0.0001, 1e-05, 1e-06]}}
