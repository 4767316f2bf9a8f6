# Paper 004 sec. 7.1: outliers left among the correspondences each estimator keeps, plain mutual
# nearest-neighbour matching vs the paper's locality + depth constraints, over 80 frame pairs drawn with
# a fixed seed: 40 from fr1/xyz (frames 5 apart), 20 from the fr3/cabinet keyframes (consecutive) and 20
# from a synthetic sequence. A kept correspondence is an outlier when, under the ground-truth motion, its
# points are more than 3 cm apart (success.outlier_cm). Run:
#   build/rgbd-bench pairwise experiments/paper004_outliers.yaml
#   /usr/bin/python3 scripts/paper004_outliers.py results/paper004_outliers
# Published (80 pairs): RANSAC 121, MSAC 109, MLESAC 113 outliers; 0 with the constraints.
name: paper004_outliers
seed: 4
threads: [2]
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
pairwise:
  pairs: 40     # per dataset, capped by what a dataset has
  gap: 1
  draws: 1
  magnitudes: [{trans_m: 0, rot_deg: 0}]   # feature methods ignore the start pose
datasets:
  - {name: fr1_xyz_stride5, data: tum_fr1_xyz, stride: 5}
  - {name: fr3_cabinet_keyframes, data: tum_fr3_cabinet_keyframes, frames: "0:21"}
  - name: synthetic_handheld
    synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 21}
methods:
  - {method: harris_surf_constrained, label: plain_ransac, params: {matcher: plain, estimator: ransac}}
  - {method: harris_surf_constrained, label: plain_msac, params: {matcher: plain, estimator: msac}}
  - {method: harris_surf_constrained, label: plain_mlesac, params: {matcher: plain, estimator: mlesac}}
  - {method: harris_surf_constrained, label: constrained_ransac, params: {matcher: constrained, estimator: ransac}}
  - {method: harris_surf_constrained, label: constrained_msac, params: {matcher: constrained, estimator: msac}}
  - {method: harris_surf_constrained, label: constrained_mlesac, params: {matcher: constrained, estimator: mlesac}}
profiles:   # scripts/reproduce.py --quick
  quick: {max_frames: 8}
