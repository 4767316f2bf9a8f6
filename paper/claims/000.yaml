# Paper 000 (sift_fpfh_icp): Parallel Implementation of 3D Modelling of Indoor Environment Using
# Microsoft Kinect Sensor. Every quantitative claim of sec. VI (Table I, Figs 4-8) and sec. VII.
# Decision rules: paper/README.md, "Claims and decision rules". Registered before the test-split runs.
paper: "000"
method: sift_fpfh_icp
claims:
  - id: parallel_faster
    central: true
    where: "sec. VI, Table I and Fig. 6"
    claim: the OpenMP version of the frame registration module takes less time than the serial one
    kind: timing
    quantity: speedup at 40 frames (every 5th), serial / 2-thread wall time, median over repeats of each repeat's own ratio
    criterion: {op: ">", value: 1.0, source: "Table I: parallel time below serial from 3 frames on (eq. 2 defines the speedup)"}
    datasets: [tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: speedup_grows_with_frames
    central: false
    where: "sec. VI, Figs 6-8 and the text below them"
    claim: the speedup rises with the number of frames registered
    kind: timing
    quantity: speedup at 40 frames minus speedup at 2 frames
    criterion: {op: ">", value: 0.0, source: "Table I: 0.89x at 2 frames, 3.71x at 40"}
    datasets: [tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: speedup_8_cores
    central: false
    where: "sec. VI, Table I; sec. VII"
    claim: speedup up to 3.75x and efficiency about 47% on an 8-core i7
    untestable: "an 8-core figure cannot be measured on this machine's 2 cores, and efficiency falls as cores are added, so a 2-core efficiency says nothing of it"
  - id: fpfh_more_accurate
    central: true
    where: "Fig. 4 and sec. VII"
    claim: inliers from FPFH correspondences are more accurate than inliers from SIFT keypoint positions alone
    quantity: per-pair translation error, FPFH minus keypoint positions, median of the paired differences (cm)
    criterion: {op: "<", value: 0.0, unit: cm, source: "Fig. 4 / sec. VII: the FPFH alignment is the better one (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: ransac_guess_helps
    central: false
    where: "sec. VII"
    claim: the RANSAC initial guess improves ICP's accuracy
    quantity: per-pair translation error, ICP from the RANSAC guess minus ICP from identity, median of the paired differences (cm)
    criterion: {op: "<", value: 0.0, unit: cm, source: "sec. VII (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
