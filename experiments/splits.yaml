# The tune and test splits of every RGB-D dataset the project uses (fair inputs).
#
# A default chosen by measuring (tuned_on: tune, `rgbd-bench methods`) is measured on the tune split only,
# with its sweep committed under experiments/tuning/. Results are reported on the test split. Each test
# set is a different stretch of a recording or a different scene, never the same frames: fr1/xyz is cut
# in halves (the camera moves over the same desk in both, so the halves are the same kind of data, not
# the same frames); the other real recordings and the synthetic seeds 100-119 are test data only.
#
# Every run on a dataset that overlaps a tune entry carries split = tune in runs.csv and a dagger (†) in the
# report's tables; one that overlaps both a tune and a test entry (frames of both) carries split = mixed
# and a double dagger (‡). `recording:` names the recording a folder is cut from where two folders share
# one: the claims registry counts a recording as one independent unit, however it is cut. Frame ranges are [first, last) over the associated frames, before any stride.
# Synthetic entries match by seed, whatever the scene and trajectory. The PCL and 3DMatch clouds of
# ../shared/datasets are single clouds, not sequences, and are used by the meshing tests only.
tune:
  - {data: tum_fr1_xyz, frames: "0:120", recording: tum_fr1_xyz}
  - {synthetic_seeds: "1:10"}
test:
  - {data: tum_fr1_xyz, frames: "120:240", recording: tum_fr1_xyz}
  - {data: tum_fr1_xyz_240_339, recording: tum_fr1_xyz}   # the 100 frames after tum_fr1_xyz: disjoint from both halves
  - {data: tum_fr1_desk_9frames}
  - {data: tum_fr3_cabinet_keyframes}
  - {data: open3d_test_data_v0.15.1/RGBD}
  - {synthetic_seeds: "100:120"}
