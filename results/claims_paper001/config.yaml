# Paper 001's claims on the test split (paper/claims/001.yaml): the paper's 4.8 x 4.8 m room with poster
# landmarks and a planar robot path (experiments/paper001_micp.yaml's scene), standard and low light (0.35),
# ten fresh synthetic test seeds (105-114). micp runs every sequence (the filtered clouds' sizes);
# `rgbd-bench localise` localises each from its landmarks (light_does_not_matter); the gate and the landmarks
# are judged on the maps of the standard-light runs against micp without the fitness gate and without
# landmarks (landmark-free: the heading and ICP only).
name: claims_paper001
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
datasets:
  - {name: robot_standard_s105, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 105, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s106, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 106, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s107, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 107, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s108, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 108, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s109, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 109, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s110, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 110, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s111, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 111, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s112, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 112, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s113, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 113, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_standard_s114, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 114, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}}
  - {name: robot_low_s105, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 105, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s106, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 106, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s107, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 107, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s108, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 108, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s109, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 109, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s110, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 110, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s111, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 111, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s112, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 112, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s113, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 113, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
  - {name: robot_low_s114, synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 114, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}}
methods:
  - {method: micp, label: micp}
  - {method: micp, label: micp_no_gate, params: {fitness_gate: false}}
  - {method: micp, label: micp_landmark_free, params: {landmarks: "off"}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [robot_standard_s105, robot_low_s105], methods: [micp, micp_no_gate], max_frames: 10}
