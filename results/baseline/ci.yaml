# Expectations of the CI regression gate, recorded with `rgbd-bench check RESULTS THIS_FILE --update`.
# Runs are deterministic: accuracy reproduces exactly, on any machine with AVX2 (synthetic frames are rendered
# with Embree's kernels capped at AVX2, harness/synth/raycaster.hpp); tolerances absorb library-version differences.
# min_speedup: serial / 2-thread wall time, the median over the repeats of each repeat's own ratio
# (frame-parallel methods); a cell's own bound, given with min_speedup_why, is kept when re-recording.
# The floor guards against a lost parallel loop (about 1.0x), not against slow code: on a shared 2-vCPU runner load
# noise alone drove cells to 1.36x, 1.42x and 1.54x in three CI runs whose code scales 1.5-2.2x when quiet, so a
# floor above 1.3 fails on noise, so the floor cannot see a method that became slower at every thread count.
# time: that slowdown. frame_time_ratio / pair_time_ratio: the cell's CPU time per frame (load included) and
# per pair (runs.csv frame_cpu_ms, pair_cpu_ms) over the time reference's CPU time per pair on the same
# dataset, per repeat of the serial runs of one run, their median; a ratio may grow by `tolerance` of its
# recorded value, justified by the gate's own repeat spread (tolerance_why).
experiment: ci_gate
tolerance:
  relative: 0.02
  absolute:
    ate_rmse_m: 0.001
    rpe_f_rot_mean_deg: 0.02
    rpe_f_trans_mean_m: 0.00050000000000000001
    rpe_s_trans_rmse_m: 0.001
    success_rate: 0.02
min_speedup: 1.25
time:
  reference: template_centroid_icp
  tolerance: 0.150
  tolerance_why: "five gate runs of the unchanged tree at bf1d869 (before its rebase onto 3fe6677, which changed none of the gated methods; one run at 1 and 2 threads, four serial; 2-vCPU machine shared with other jobs, load 4.7-6.4): the largest deviation of a ratio from its recorded value was 7.2% (sift_projection_rigid_ransac on fr1_xyz_0_45, per frame), the widest range over the runs 10.1% of the median; 15% is twice the former and half the 30% slowdown CiGate.APlantedSlowdownOfThirtyPercentPerFrameFails plants"
cells:
  - method: sift_projection
    dataset: synthetic_room
    ate_rmse_m: 0.010332
    rpe_f_trans_mean_m: 0.005714
    rpe_f_rot_mean_deg: 0.124913
    success_rate: 1.000000
    frame_time_ratio: 0.720224
    pair_time_ratio: 0.158786
    min_speedup: 1.25
  - method: sift_projection_rigid_ransac
    dataset: synthetic_room
    ate_rmse_m: 0.003606
    rpe_f_trans_mean_m: 0.003886
    rpe_f_rot_mean_deg: 0.083542
    success_rate: 1.000000
    frame_time_ratio: 0.740951
    pair_time_ratio: 0.165631
    min_speedup: 1.25
  - method: sift_fpfh_icp
    dataset: synthetic_room
    ate_rmse_m: 0.068672
    rpe_f_trans_mean_m: 0.018928
    rpe_f_rot_mean_deg: 1.302417
    success_rate: 0.310300
    frame_time_ratio: 5.373798
    pair_time_ratio: 1.340554
    min_speedup: 1.25
  - method: surf_ndt
    dataset: synthetic_room
    ate_rmse_m: 0.003702
    rpe_f_trans_mean_m: 0.001597
    rpe_f_rot_mean_deg: 0.118942
    success_rate: 1.000000
    frame_time_ratio: 0.312580
    pair_time_ratio: 1.272825
    min_speedup: 1.25
  - method: template_centroid_icp
    dataset: synthetic_room
    ate_rmse_m: 0.170718
    rpe_f_trans_mean_m: 0.030402
    rpe_f_rot_mean_deg: 1.318547
    success_rate: 1.000000
    min_speedup: 1.25
  - method: sift_projection
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.327165
    rpe_f_trans_mean_m: 0.055161
    rpe_f_rot_mean_deg: 3.574171
    rpe_s_trans_rmse_m: 0.933174
    success_rate: 0.318200
    frame_time_ratio: 0.878806
    pair_time_ratio: 0.421027
    min_speedup: 1.25
  - method: sift_projection_rigid_ransac
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.015049
    rpe_f_trans_mean_m: 0.006853
    rpe_f_rot_mean_deg: 0.367169
    rpe_s_trans_rmse_m: 0.029998
    success_rate: 1.000000
    frame_time_ratio: 0.898614
    pair_time_ratio: 0.418303
    min_speedup: 1.25
  - method: sift_fpfh_icp
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.013978
    rpe_f_trans_mean_m: 0.008449
    rpe_f_rot_mean_deg: 0.622416
    rpe_s_trans_rmse_m: 0.046967
    success_rate: 1.000000
    frame_time_ratio: 1.434048
    pair_time_ratio: 0.402569
    min_speedup: 1.25
  - method: surf_ndt
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.016951
    rpe_f_trans_mean_m: 0.004860
    rpe_f_rot_mean_deg: 0.522783
    rpe_s_trans_rmse_m: 0.033436
    success_rate: 1.000000
    frame_time_ratio: 0.304524
    pair_time_ratio: 0.676975
    min_speedup: 1.25
  - method: template_centroid_icp
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.021712
    rpe_f_trans_mean_m: 0.006879
    rpe_f_rot_mean_deg: 0.555377
    rpe_s_trans_rmse_m: 0.055247
    success_rate: 1.000000
    min_speedup: 1.25
