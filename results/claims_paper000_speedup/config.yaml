# Paper 000's speedup claims on the test split (paper/claims/000.yaml: parallel_faster,
# speedup_grows_with_frames): serial against 2-thread wall time of the first 2 and all 40 frames (every 5th)
# of the Table I scene and path, on ten fresh synthetic test seeds (105-114, run by no earlier experiment), 3
# repeats each (summary.json's speedup: the median of each repeat's own ratio).
name: claims_paper000_speedup
seed: 1
threads: [1, 2]
repeats: 3
# The frames are decoded inside the timed cells, in parallel like the rest of the pipeline, as the paper times
# its whole pipeline (harness/io/frame_cache.hpp serves the other experiments).
frame_cache: false
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
# render_every 5: the generator renders only the frames stride 5 reads (the same images as a full render).
datasets:
  - {name: synthetic_s105__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 105, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s105__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 105, render_every: 5}, stride: 5}
  - {name: synthetic_s106__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 106, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s106__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 106, render_every: 5}, stride: 5}
  - {name: synthetic_s107__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 107, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s107__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 107, render_every: 5}, stride: 5}
  - {name: synthetic_s108__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 108, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s108__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 108, render_every: 5}, stride: 5}
  - {name: synthetic_s109__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 109, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s109__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 109, render_every: 5}, stride: 5}
  - {name: synthetic_s110__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 110, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s110__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 110, render_every: 5}, stride: 5}
  - {name: synthetic_s111__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 111, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s111__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 111, render_every: 5}, stride: 5}
  - {name: synthetic_s112__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 112, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s112__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 112, render_every: 5}, stride: 5}
  - {name: synthetic_s113__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 113, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s113__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 113, render_every: 5}, stride: 5}
  - {name: synthetic_s114__n02, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 114, render_every: 5}, stride: 5, frames: "0:10"}
  - {name: synthetic_s114__n40, synthetic: {scene: room-7x10, trajectory: handheld, frames: 200, seed: 114, render_every: 5}, stride: 5}
methods:
  - method: sift_fpfh_icp
profiles:   # scripts/reproduce.py --quick
  quick: {repeats: 1, datasets: [synthetic_s105__n02, synthetic_s105__n40], max_frames: 8}
