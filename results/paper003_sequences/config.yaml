# Paper 003 (surf_ndt) over whole sequences: ATE, RPE and ms per stage on TUM fr1/xyz (every frame and
# every 5th) and a synthetic hand-held sequence, plus the merged cloud and its greedy-projection mesh
# (the paper's Fig. 8 "nearest neighbour triangulation"): maps/*.ply and maps/*_mesh.ply.
name: paper003_sequences
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
map: {min_translation: 0.10, voxel: 0.02, mesh: greedy_projection, mesh_radius: 0.06}
datasets:
  - {name: fr1_xyz, data: tum_fr1_xyz}
  - {name: fr1_xyz_s5, data: tum_fr1_xyz, stride: 5}
  - {name: synthetic, synthetic: {scene: room-4x5, trajectory: handheld, frames: 100, seed: 3}}
methods:
  - method: surf_ndt
profiles:   # scripts/reproduce.py --quick
  quick: {max_frames: 30}
