# Paper 000, Table I and Figs 6-8: serial vs parallel time of the frame-registration pipeline
# (sift_fpfh_icp) for 2..40 frames, every 5th frame (the paper's stride) of TUM fr1/xyz and of a
# synthetic hand-held sequence; serial (1 thread) and parallel (2 threads = this machine's cores) side by
# side in one process, 3 repeats each (medians). On the synthetic rooms (flat textured walls, boxes) FPFH
# finds few distinctive geometric matches, so many synthetic pairs fail: the timing is what counts there.
# Table and plots:
#   /usr/bin/python3 scripts/paper000_table1.py results/paper000_table1
name: paper000_table1
seed: 1
threads: [1, 2]
repeats: 3
# The frames are decoded inside the timed cells, in parallel like the rest of the pipeline, as the paper times
# its whole pipeline (harness/io/frame_cache.hpp serves the other experiments).
frame_cache: false
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
# render_every 5: the generator renders only the frames stride 5 reads (the same images as a full render).
datasets:
  - {name: fr1_xyz_n02, data: tum_fr1_xyz, stride: 5, frames: "0:10"}
  - {name: fr1_xyz_n03, data: tum_fr1_xyz, stride: 5, frames: "0:15"}
  - {name: fr1_xyz_n04, data: tum_fr1_xyz, stride: 5, frames: "0:20"}
  - {name: fr1_xyz_n05, data: tum_fr1_xyz, stride: 5, frames: "0:25"}
  - {name: fr1_xyz_n06, data: tum_fr1_xyz, stride: 5, frames: "0:30"}
  - {name: fr1_xyz_n07, data: tum_fr1_xyz, stride: 5, frames: "0:35"}
  - {name: fr1_xyz_n08, data: tum_fr1_xyz, stride: 5, frames: "0:40"}
  - {name: fr1_xyz_n09, data: tum_fr1_xyz, stride: 5, frames: "0:45"}
  - {name: fr1_xyz_n10, data: tum_fr1_xyz, stride: 5, frames: "0:50"}
  - {name: fr1_xyz_n16, data: tum_fr1_xyz, stride: 5, frames: "0:80"}
  - {name: fr1_xyz_n24, data: tum_fr1_xyz, stride: 5, frames: "0:120"}
  - {name: fr1_xyz_n32, data: tum_fr1_xyz, stride: 5, frames: "0:160"}
  - {name: fr1_xyz_n40, data: tum_fr1_xyz, stride: 5, frames: "0:200"}
  - {name: synthetic_n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_n03, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:15"}
  - {name: synthetic_n04, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:20"}
  - {name: synthetic_n05, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:25"}
  - {name: synthetic_n06, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:30"}
  - {name: synthetic_n07, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:35"}
  - {name: synthetic_n08, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:40"}
  - {name: synthetic_n09, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:45"}
  - {name: synthetic_n10, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:50"}
  - {name: synthetic_n16, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:80"}
  - {name: synthetic_n24, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:120"}
  - {name: synthetic_n32, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:160"}
  - {name: synthetic_n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 1, render_every: 5}, stride: 5, frames: "0:200"}
methods:
  - method: sift_fpfh_icp
profiles:   # scripts/reproduce.py --quick
  quick: {repeats: 1, datasets: [fr1_xyz_n02, fr1_xyz_n05, fr1_xyz_n10, synthetic_n02, synthetic_n05, synthetic_n10]}
