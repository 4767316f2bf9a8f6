# Paper 000's accuracy claims on the test split (paper/claims/000.yaml): FPFH correspondences against SIFT
# keypoint positions (Fig. 4, fpfh_more_accurate), ICP from the RANSAC guess against ICP from the identity
# (sec. VII, ransac_guess_helps) and surface SIFT keypoints against the colour image's 2D SIFT keypoints
# (sec. VII, surface_sift_keypoints_better), on the same pairs of the Table I scene and path, every 5th
# frame, ten fresh synthetic test seeds (105-114).
name: claims_paper000_fig4
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
# render_every 5: the generator renders only the frames stride 5 reads (the same images as a full render).
datasets:
  - {name: synthetic_s105, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 105, render_every: 5}, stride: 5}
  - {name: synthetic_s106, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 106, render_every: 5}, stride: 5}
  - {name: synthetic_s107, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 107, render_every: 5}, stride: 5}
  - {name: synthetic_s108, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 108, render_every: 5}, stride: 5}
  - {name: synthetic_s109, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 109, render_every: 5}, stride: 5}
  - {name: synthetic_s110, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 110, render_every: 5}, stride: 5}
  - {name: synthetic_s111, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 111, render_every: 5}, stride: 5}
  - {name: synthetic_s112, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 112, render_every: 5}, stride: 5}
  - {name: synthetic_s113, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 113, render_every: 5}, stride: 5}
  - {name: synthetic_s114, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 114, render_every: 5}, stride: 5}
methods:
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_fpfh}
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_sift_xyz, params: {correspondences: sift_xyz}}
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_identity, params: {initial_guess: identity}}
  - {method: sift_fpfh_icp, label: sift_fpfh_icp_image_keypoints, params: {keypoints: image_sift}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [synthetic_s105], max_frames: 8}
