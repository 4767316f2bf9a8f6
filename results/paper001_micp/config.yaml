# Paper 001: `micp` on a synthetic robot sequence (camera 0.5 m above the floor,
# planar motion, 24 poster landmarks 0.8 m high, so that three are in view almost everywhere as in the paper) in standard and low light, with and without the
# fitness gate, and landmark-free on TUM fr1/xyz (no landmarks.txt there: the report's global counts
# show frames_by_landmarks = 0). Tables I/II: `rgbd-bench localise DATASET --places 3` on the
# generated robot sequences (results/paper001_micp/data/...). Both robot sequences go through the Kinect model
# (kinect_model.hpp): low light (0.35) is the auto exposure's longer exposure (motion blur) and higher gain (shot and
# read noise), not a colour multiplier; the room stays the box room, whose walls carry the posters.
name: paper001_micp
seed: 1
threads: [2]
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
map: {min_translation: 0, voxel: 0.02}   # every frame fused by the final poses: `rgbd-bench mesh` gives the map's distance to the true surfaces
datasets:
  - name: robot_standard_light
    synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 1, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2}
  - name: robot_low_light
    synthetic: {scene: room-4.8x4.8, sensor: kinect, trajectory: robot, frames: 60, seed: 1, landmarks: 24, landmark_height: 0.8, boxes: 4, free_boxes: 2, lighting: 0.35}
  - {name: fr1_xyz, data: tum_fr1_xyz}
methods:
  - {method: micp, label: micp}
  - {method: micp, label: micp_no_gate, params: {fitness_gate: false}}
  - {method: micp, label: micp_landmark_free, params: {landmarks: "off"}}
profiles:   # scripts/reproduce.py --quick
  quick: {datasets: [robot_standard_light, robot_low_light], methods: [micp], max_frames: 20}
  # scripts/trajectories.py's suite: micp on fr1/xyz, the trajectory that depended on the CPU's instruction set
  fr1_xyz: {datasets: [fr1_xyz], methods: [micp]}
