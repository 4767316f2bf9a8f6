# Paper 004 sec. 7.1 on the test split (paper/claims/004.yaml: constrained_no_outliers,
# constraints_cut_outliers, faster_than_ransac): `rgbd-bench pairwise` over seeded consecutive pairs, plain vs
# constrained matching x RANSAC / MSAC / MLESAC, as experiments/paper004_outliers.yaml, on test data only.
name: claims_paper004_outliers
seed: 4
threads: [2]
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
pairwise:
  pairs: 40
  gap: 1
  draws: 1
  magnitudes: [{trans_m: 0, rot_deg: 0}]
datasets:
  - {name: fr1_xyz_120_240, data: tum_fr1_xyz, frames: "120:240", stride: 5}
  - {name: fr1_xyz_240_339, data: tum_fr1_xyz_240_339, stride: 5}
  - {name: fr3_cabinet_keyframes, data: tum_fr3_cabinet_keyframes, frames: "0:21"}
  - {name: synthetic_s100, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 100}}
  - {name: synthetic_s101, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 101}}
  - {name: synthetic_s102, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 102}}
methods:
  - {method: harris_surf_constrained, label: plain_ransac, params: {matcher: plain, estimator: ransac}}
  - {method: harris_surf_constrained, label: plain_msac, params: {matcher: plain, estimator: msac}}
  - {method: harris_surf_constrained, label: plain_mlesac, params: {matcher: plain, estimator: mlesac}}
  - {method: harris_surf_constrained, label: constrained_ransac, params: {matcher: constrained, estimator: ransac}}
  - {method: harris_surf_constrained, label: constrained_msac, params: {matcher: constrained, estimator: msac}}
  - {method: harris_surf_constrained, label: constrained_mlesac, params: {matcher: constrained, estimator: mlesac}}
profiles:   # scripts/reproduce.py --quick
  quick: {max_frames: 8}
