# Paper 001's claims on the test split (paper/claims/001.yaml): micp with and without the fitness gate on
# the robot sequence of experiments/paper001_micp.yaml at test seeds 100-102, standard and low light
# (0.35), and on two disjoint test chunks of fr1/xyz (landmark-free); then `rgbd-bench localise --csv`
# on each robot sequence (Tables I/II: every frame's position from the landmarks).
name: claims_paper001
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: robot_standard_s100, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 100, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s101, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 101, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s102, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 102, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_low_s100, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 100, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s101, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 101, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s102, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 102, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: fr1_xyz_120_240, data: tum_fr1_xyz, frames: "120:240"}
  - {name: fr1_xyz_240_339, data: tum_fr1_xyz_240_339}
methods:
  - {method: micp, label: micp}
  - {method: micp, label: micp_no_gate, params: {fitness_gate: false}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [robot_standard_s100, robot_standard_s101, robot_standard_s102, robot_low_s100, robot_low_s101, robot_low_s102], methods: [micp], max_frames: 10}
