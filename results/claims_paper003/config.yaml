# Paper 003's claims on the test split (paper/claims/003.yaml): surf_ndt from the feature guess vs from
# identity on the same pairs: two disjoint fr1/xyz test chunks at strides 1, 5 and 20, the fr3/cabinet
# keyframes, and the synthetic scene of experiments/paper003_ndt_init.yaml at test seeds 100-102.
# surf_ndt_no_filter keeps every FLANN match (no homography filter) and stops at the feature guess: the
# "before" of homography_removes_bad_matches (Figs 9-11), its pairs wrong by more than outlier_cm counted
# under the true motion against those the filter keeps.
name: claims_paper003
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2, outlier_cm: 3}
datasets:
  - {name: fr1_xyz_120_240__s1, data: tum_fr1_xyz, frames: "120:240"}
  - {name: fr1_xyz_120_240__s5, data: tum_fr1_xyz, frames: "120:240", stride: 5}
  - {name: fr1_xyz_120_240__s20, data: tum_fr1_xyz, frames: "120:240", stride: 20}
  - {name: fr1_xyz_240_339__s1, data: tum_fr1_xyz_240_339}
  - {name: fr1_xyz_240_339__s5, data: tum_fr1_xyz_240_339, stride: 5}
  - {name: fr1_xyz_240_339__s20, data: tum_fr1_xyz_240_339, stride: 20}
  - {name: fr3_cabinet_keyframes__s1, data: tum_fr3_cabinet_keyframes}
  - {name: synthetic_s100__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 100}, stride: 5}
  - {name: synthetic_s101__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 101}, stride: 5}
  - {name: synthetic_s102__s5, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 102}, stride: 5}
methods:
  - {method: surf_ndt, label: surf_ndt_feature_guess}
  - {method: surf_ndt, label: surf_ndt_identity, params: {initial_guess: identity}}
  - {method: surf_ndt, label: surf_ndt_no_filter, params: {match_filter: none, ndt_iterations: 0}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [fr1_xyz_240_339__s5, synthetic_s100__s5], max_frames: 12}
