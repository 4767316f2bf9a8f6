# Paper 004's outlier claims on the test split (paper/claims/004.yaml): the pairwise benchmark (rgbd-bench
# pairwise) on 20 consecutive pairs of the synthetic scene of experiments/paper004_outliers.yaml, ten fresh
# synthetic test seeds (105-114), every estimator with plain and with constrained matches, from the true
# relative pose (unperturbed: the matcher and the estimator find their own); a kept match is an outlier when
# its two points lie more than outlier_cm apart under the true motion.
name: claims_paper004_outliers
seed: 4
threads: [2]
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
pairwise:
  pairs: 20
  gap: 1
  draws: 1
  magnitudes: [{trans_m: 0, rot_deg: 0}]
datasets:
  - {name: synthetic_s105, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 105}}
  - {name: synthetic_s106, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 106}}
  - {name: synthetic_s107, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 107}}
  - {name: synthetic_s108, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 108}}
  - {name: synthetic_s109, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 109}}
  - {name: synthetic_s110, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 110}}
  - {name: synthetic_s111, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 111}}
  - {name: synthetic_s112, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 112}}
  - {name: synthetic_s113, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 113}}
  - {name: synthetic_s114, synthetic: {scene: room-4x5, trajectory: handheld, frames: 21, seed: 114}}
methods:
  - {method: harris_surf_constrained, label: plain_ransac, params: {matcher: plain, estimator: ransac}}
  - {method: harris_surf_constrained, label: plain_msac, params: {matcher: plain, estimator: msac}}
  - {method: harris_surf_constrained, label: plain_mlesac, params: {matcher: plain, estimator: mlesac}}
  - {method: harris_surf_constrained, label: constrained_ransac, params: {matcher: constrained, estimator: ransac}}
  - {method: harris_surf_constrained, label: constrained_msac, params: {matcher: constrained, estimator: msac}}
  - {method: harris_surf_constrained, label: constrained_mlesac, params: {matcher: constrained, estimator: mlesac}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [synthetic_s105], max_frames: 8}
