# The main job (README): the embedded default, no download. A synthetic 7 m x 10 m room (the size of
# paper 002's Table 1 room) seen hand-held and by a camera rotating in place, registered with
# sift_projection as the paper describes it (affine least squares) and with the rigid variant, at 1 and
# 2 threads (the serial baseline and the parallel run, same process, same allocator settings).
name: default
seed: 1
threads: [1, 2]
# glibc malloc: keep freed memory instead of returning it to the kernel after every large frame buffer
# (mmap threshold at its 32 MiB maximum, trim at 1 GiB). Measured here: without it the serial run paid
# ~40% more time in page faults than the parallel one that follows it, inflating "speedup" to 2.4x.
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
repeats: 1
success: {max_trans_cm: 5, max_rot_deg: 2}
# Fused map per run (maps/*.ply, for review in MeshLab / Open3D): a frame is inserted when it moved more
# than 10 cm since the last inserted one (paper 000, sec. G), then the model is voxel-downsampled.
map: {min_translation: 0.10, voxel: 0.02}
datasets:
  - name: synthetic_handheld
    synthetic: {scene: room-7x10, trajectory: handheld, frames: 90, seed: 1}
  - name: synthetic_rotate
    synthetic: {scene: room-7x10, trajectory: rotate, frames: 60, seed: 2}
methods:
  - method: sift_projection            # paper 002 as published: 12-unknown least squares (eq 12)
  - method: sift_projection
    label: sift_projection_rigid       # the same matches, rigid Umeyama/Kabsch estimate
    params: {estimator: rigid}
  - method: sift_projection
    label: sift_projection_rigid_ransac  # not in the paper: RANSAC outlier rejection before the rigid estimate
    params: {estimator: rigid, ransac: true}
