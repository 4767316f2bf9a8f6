# Paper 003 (surf_ndt), Figs. 6 vs 7: NDT started from the SURF feature guess vs NDT from identity, over
# frame pairs of increasing baseline (fr1/xyz every 1st, 5th, 10th, 20th frame; the fr3/cabinet keyframes;
# a synthetic hand-held sequence), plus what each stage adds: the feature guess alone (no NDT) and the
# paper's own sec. 5 suggestion (RANSAC on a rigid 3D model instead of the 2D homography).
# Per-pair success against ground truth, rotation / translation error and NDT time: report.md and
# pairs.csv (column ms.ndt); `scripts/paper003_ndt_init.py results/paper003_ndt_init` tabulates them.
name: paper003_ndt_init
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: fr1_xyz_s1, data: tum_fr1_xyz}
  - {name: fr1_xyz_s5, data: tum_fr1_xyz, stride: 5}
  - {name: fr1_xyz_s10, data: tum_fr1_xyz, stride: 10}
  - {name: fr1_xyz_s20, data: tum_fr1_xyz, stride: 20}
  - {name: fr3_cabinet_keyframes, data: tum_fr3_cabinet_keyframes}
  - {name: synthetic_s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 3}, stride: 5}
methods:
  - method: surf_ndt
    label: surf_ndt_feature_guess          # the paper's pipeline (Fig. 6)
  - method: surf_ndt
    label: surf_ndt_identity               # NDT without the feature guess (Fig. 7)
    params: {initial_guess: identity}
  - method: surf_ndt
    label: surf_ndt_guess_only             # the least-squares feature guess, no NDT
    params: {ndt_iterations: 0}
  - method: surf_ndt
    label: surf_ndt_rigid3d                # the paper's sec. 5 suggestion: 3D RANSAC instead of the homography
    params: {match_filter: rigid3d}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [fr1_xyz_s10, synthetic_s5], methods: [surf_ndt_feature_guess, surf_ndt_identity], max_frames: 12}
