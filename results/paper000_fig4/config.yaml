# Paper 000, Fig. 4: correspondences from FPFH descriptors vs from 3D SIFT keypoint positions only,
# both followed by RANSAC and ICP; inlier counts and final error on fr1/xyz (every 5th frame) and a
# synthetic hand-held sequence.
name: paper000_fig4
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
# Fused map per run (maps/*.ply, for review in MeshLab / Open3D): a frame is inserted when it moved more
# than 10 cm since the last inserted one (paper 000, sec. G), then the model is voxel-downsampled.
map: {min_translation: 0.10, voxel: 0.02}
# render_every 5: the generator renders only the frames stride 5 reads (the same images as a full render).
datasets:
  - {name: fr1_xyz_s5, data: tum_fr1_xyz, stride: 5}
  - {name: synthetic_s5, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5}
methods:
  - method: sift_fpfh_icp
    label: sift_fpfh_icp_fpfh
  - method: sift_fpfh_icp
    label: sift_fpfh_icp_sift_xyz
    params: {correspondences: sift_xyz}
profiles:   # scripts/reproduce.py --quick
  quick: {max_frames: 10}
