# Paper 002, Table 1: width between opposite walls of the reconstructed room, measured at 10 places, vs
# the real width. The paper's model: the robot static, turning around the room (sec. 3.5, Fig. 19); its
# rooms: 7 m and 10 m. Here one synthetic 7 m x 10 m room gives both widths; camera turning in place.
# Through the Kinect model, as paper 001's rooms: the paper measured with a Kinect, whose depth
# at the 10 m room's walls (5 m away) is quantised in ~7 cm steps, and whose missing depth is what its
# depth check removes (sec. 4: about half the matches). The analytic renderer's exact, everywhere-valid
# depth tested neither.
#   ./build/rgbd-bench run experiments/paper002_table1.yaml --output results/paper002_table1
#   ./build/rgbd-bench room-width results/paper002_table1        # room_width.md, room_width.csv
name: paper002_table1
seed: 1
threads: 1
allocator: {trim_threshold: 1073741824, mmap_threshold: 33554432}
success: {max_trans_cm: 5, max_rot_deg: 2}
# Every frame joins the map (the camera turns in place: paper 000's 10 cm rule would keep the first
# frame alone); 2 cm voxels (paper 002 sec. 2.1 down-samples the final model).
map: {min_translation: 0.0, voxel: 0.02, max_depth: 6.0}  # the 10 m walls are 5 m from the camera
datasets:
  - name: room_7x10_rotate
    synthetic: {scene: room-7x10, sensor: kinect, trajectory: rotate, frames: 60, seed: 2}
methods:
  - method: sift_projection            # paper 002 as published: 12-unknown least squares (eq 12)
  - method: sift_projection
    label: sift_projection_rigid_ransac
    params: {estimator: rigid, ransac: true}
profiles:   # scripts/reproduce.py --quick
  quick: {methods: [sift_projection]}
published:   # the report prints these beside ours; matches_mean is the matches left after the depth check
  - {method: sift_projection, dataset: room_7x10_rotate, metric: matches_mean, value: 100,
     source: "paper 002, sec. 4: about 200 descriptor matches per pair, about 100 after the depth check (Kinect, real room)"}
