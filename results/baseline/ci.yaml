# Expectations of the CI regression gate, recorded with `rgbd-bench check RESULTS THIS_FILE --update`.
# Runs are deterministic: accuracy reproduces exactly; tolerances absorb library-version differences.
# min_speedup: serial / 2-thread wall time of the same run (frame-parallel methods); a cell's own
# bound, given with min_speedup_why, is kept when re-recording.
experiment: ci_gate
tolerance:
  relative: 0.02
  absolute:
    ate_rmse_m: 0.001
    rpe_f_rot_mean_deg: 0.02
    rpe_f_trans_mean_m: 0.00050000000000000001
    rpe_s_trans_rmse_m: 0.001
    success_rate: 0.02
min_speedup: 1.6000000000000001
cells:
  - method: sift_projection
    dataset: synthetic_room
    ate_rmse_m: 0.010376
    rpe_f_trans_mean_m: 0.005707
    rpe_f_rot_mean_deg: 0.124726
    success_rate: 1.000000
    min_speedup: 1.45
    min_speedup_why: 30 SIFT frames scale 1.57-1.89x in four gate runs on this 2-vCPU machine (their frame phase 1.42-1.57x in the slowest; why SIFT scales worse than the other cells here is not explained); 1.45 still fails a lost parallel loop (1.0x) without failing on load noise
  - method: sift_projection_rigid_ransac
    dataset: synthetic_room
    ate_rmse_m: 0.003582
    rpe_f_trans_mean_m: 0.003883
    rpe_f_rot_mean_deg: 0.083428
    success_rate: 1.000000
    min_speedup: 1.45
    min_speedup_why: 30 SIFT frames scale 1.57-1.89x in four gate runs on this 2-vCPU machine (their frame phase 1.42-1.57x in the slowest; why SIFT scales worse than the other cells here is not explained); 1.45 still fails a lost parallel loop (1.0x) without failing on load noise
  - method: sift_fpfh_icp
    dataset: synthetic_room
    ate_rmse_m: 0.067521
    rpe_f_trans_mean_m: 0.018770
    rpe_f_rot_mean_deg: 1.281699
    success_rate: 0.344800
    min_speedup: 1.6000000000000001
  - method: surf_ndt
    dataset: synthetic_room
    ate_rmse_m: 0.003702
    rpe_f_trans_mean_m: 0.001597
    rpe_f_rot_mean_deg: 0.118944
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
  - method: template_centroid_icp
    dataset: synthetic_room
    ate_rmse_m: 0.170718
    rpe_f_trans_mean_m: 0.030401
    rpe_f_rot_mean_deg: 1.318545
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
  - method: sift_projection
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.327165
    rpe_f_trans_mean_m: 0.055161
    rpe_f_rot_mean_deg: 3.574171
    rpe_s_trans_rmse_m: 0.933174
    success_rate: 0.318200
    min_speedup: 1.6000000000000001
  - method: sift_projection_rigid_ransac
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.015049
    rpe_f_trans_mean_m: 0.006853
    rpe_f_rot_mean_deg: 0.367169
    rpe_s_trans_rmse_m: 0.029998
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
  - method: sift_fpfh_icp
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.013978
    rpe_f_trans_mean_m: 0.008449
    rpe_f_rot_mean_deg: 0.622416
    rpe_s_trans_rmse_m: 0.046967
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
  - method: surf_ndt
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.016951
    rpe_f_trans_mean_m: 0.004860
    rpe_f_rot_mean_deg: 0.522783
    rpe_s_trans_rmse_m: 0.033436
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
  - method: template_centroid_icp
    dataset: fr1_xyz_0_45
    ate_rmse_m: 0.021712
    rpe_f_trans_mean_m: 0.006879
    rpe_f_rot_mean_deg: 0.555377
    rpe_s_trans_rmse_m: 0.055247
    success_rate: 1.000000
    min_speedup: 1.6000000000000001
