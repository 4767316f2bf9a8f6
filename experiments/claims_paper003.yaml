# Paper 003's claims on the test split (paper/claims/003.yaml): the synthetic scene of
# experiments/paper003_ndt_init.yaml every 5th frame, ten fresh synthetic test seeds (105-114), the same
# pairs for every variant: NDT from the feature guess (the paper's pipeline), from the identity (Fig. 7),
# the guess alone (Fig. 5), the guess alone without the homography filter (the "before" of Figs 3-4), the
# pipeline with 2D SIFT instead of SURF, and point-to-point ICP instead of NDT from the guess and from the
# identity (sec. 3.2's asides).
name: claims_paper003
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
datasets:
  - {name: synthetic_s105__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 105}, stride: 5}
  - {name: synthetic_s106__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 106}, stride: 5}
  - {name: synthetic_s107__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 107}, stride: 5}
  - {name: synthetic_s108__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 108}, stride: 5}
  - {name: synthetic_s109__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 109}, stride: 5}
  - {name: synthetic_s110__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 110}, stride: 5}
  - {name: synthetic_s111__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 111}, stride: 5}
  - {name: synthetic_s112__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 112}, stride: 5}
  - {name: synthetic_s113__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 113}, stride: 5}
  - {name: synthetic_s114__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 114}, stride: 5}
methods:
  - {method: surf_ndt, label: surf_ndt_feature_guess}
  - {method: surf_ndt, label: surf_ndt_identity, params: {initial_guess: identity}}
  - {method: surf_ndt, label: surf_ndt_guess_only, params: {ndt_iterations: 0}}
  - {method: surf_ndt, label: surf_ndt_no_filter, params: {match_filter: none, ndt_iterations: 0}}
  - {method: surf_ndt, label: surf_ndt_sift, params: {features: sift}}
  - {method: surf_ndt, label: surf_ndt_icp_guess, params: {refine: icp}}
  - {method: surf_ndt, label: surf_ndt_icp_identity, params: {refine: icp, initial_guess: identity}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [synthetic_s105__s5], max_frames: 8}
