# Paper 000 (sift_fpfh_icp): Parallel Implementation of 3D Modelling of Indoor Environment Using Microsoft
# Kinect Sensor. Every claim of sec. VI (Table I, Figs 4-8) and sec. VII, each located by the line and
# sentence of ../shared/papers/000_*.txt it rests on (the digest lets `rgbd-bench claims --check` show the
# text is still that sentence). The rules, the units and the intervals: docs/claims.md.
paper: "000"
method: sift_fpfh_icp
text: 000_c2820ccc11bfd9ea.txt
claims:
  - id: parallel_faster
    central: true
    where: "sec. VI, Table I"
    source: {line: 190, sentence: 1, digest: 12c6f9f81fd3b3d8}
    claim: the OpenMP version of the frame registration module takes less time than the serial one
    shape: timing_ratio
    quantity: speedup at 40 frames (every 5th), serial over 2-thread wall time, the median over 3 repeats of each repeat's own ratio, per seed
    measure: {kind: speedup, folder: claims_paper000_speedup, at: most}
    failures: timed
    criterion: {op: ">", value: 1.0, basis: sign, note: "Table I's parallel times lie below the serial ones from 3 frames on; eq. 2 defines the speedup; no 2-core figure"}
    units: "synthetic:105:115"
  - id: speedup_grows_with_frames
    central: false
    where: "sec. VI, Figs 6-8"
    source: {line: 229, sentence: 1, digest: f69bbb9c52033d2b}
    claim: the speedup rises with the number of frames registered
    shape: timing_ratio
    quantity: speedup at 40 frames minus speedup at 2 frames, per seed
    measure: {kind: speedup, folder: claims_paper000_speedup, at: growth}
    failures: timed
    criterion: {op: ">", value: 0.0, basis: sign, note: "the text says results get better with more frames; Table I rises from 0.89x at 2 frames to 3.71x at 40"}
    units: "synthetic:105:115"
  - id: speedup_8_cores
    central: false
    where: "sec. VI, Table I; sec. VII"
    source: {line: 229, sentence: 3, digest: 5a68d04dd0e2c551}
    claim: a speedup of up to 3.7x and an efficiency of about 47% on an 8-core i7
    untestable: "an 8-core figure cannot be measured on this machine's 2 cores, and efficiency falls as cores are added, so a 2-core efficiency says nothing of it"
  - id: fpfh_more_accurate
    central: true
    where: "sec. VII; Fig. 4"
    source: {line: 233, sentence: 2, digest: 79be8c45e91a4690}
    claim: inliers from FPFH correspondences are more accurate than inliers from SIFT keypoint positions alone
    shape: rate_difference
    quantity: share of pairs within the success bounds, FPFH correspondences minus keypoint positions, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper000_fig4, a: sift_fpfh_icp_fpfh, b: sift_fpfh_icp_sift_xyz}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
    protocol: [paper000_fig4]
  - id: ransac_guess_helps
    central: false
    where: "sec. VII"
    source: {line: 233, sentence: 3, digest: 323b2a48736064c5}
    claim: the initial guess RANSAC finds improves ICP's accuracy (a small wrong guess may lead to bad results)
    shape: rate_difference
    quantity: share of pairs within the success bounds, ICP from the RANSAC guess minus ICP from the identity, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper000_fig4, a: sift_fpfh_icp_fpfh, b: sift_fpfh_icp_identity}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: surface_sift_keypoints_better
    central: false
    where: "sec. VII"
    source: {line: 233, sentence: 1, digest: 905e582c1a7ffe05}
    claim: surface SIFT points as keypoints give better alignments than normal keypoints (read as sec. IV-B's 2D SIFT keypoints of the colour image, against sec. IV-C's surface SIFT; the paper does not define them)
    shape: rate_difference
    quantity: share of pairs within the success bounds, 3D SIFT keypoints minus the image's 2D SIFT keypoints back-projected, FPFH and RANSAC and ICP alike, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper000_fig4, a: sift_fpfh_icp_fpfh, b: sift_fpfh_icp_image_keypoints}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
