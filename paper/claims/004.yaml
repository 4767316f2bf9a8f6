# Paper 004 (harris_surf_constrained): 3D indoor reconstruction using Kinect sensor with locality constraint.
# Every claim of sec. 6 and sec. 7 (Fig. 5, sec. 7.1, sec. 7.2), each located by the line and sentence of
# ../shared/papers/004_*.txt it rests on. The rules, the units and the intervals: docs/claims.md.
paper: "004"
method: harris_surf_constrained
text: 004_dd02c827a1d76613.txt
claims:
  - id: constrained_no_outliers
    central: true
    where: "sec. 7.1, over 80 image pairs"
    source: {line: 180, sentence: 3, digest: bf61b92f803c358e}
    claim: with the locality and depth constraints every mismatch is removed
    shape: count_rate
    quantity: outliers (kept matches more than 3 cm apart under the true motion) per estimated pair, the constrained matcher with RANSAC, per seed
    measure: {kind: pairwise_outliers_per_pair, folder: claims_paper004_outliers, method: constrained_ransac}
    failures: unmeasured_leave
    criterion: {op: "<=", value: 0.0375, basis: zero, note: "no outlier in 80 pairs: a rate the paper's own data cannot tell from 3 / 80 per pair (the rule of three)"}
    units: "synthetic:105:115"
    protocol: [paper004_outliers]
  - id: constraints_cut_outliers
    central: true
    where: "sec. 7.1: 121 / 109 / 113 outliers for RANSAC / MSAC / MLESAC on plain matches"
    source: {line: 180, sentence: 2, digest: dc6bcb2b6fadb9d5}
    claim: the constraints leave fewer outliers than RANSAC, MSAC and MLESAC on plain matches
    shape: paired_difference
    quantity: outliers over kept matches, the constrained matcher minus the plain one, mean over the pairs both estimated, for each estimator; per seed the least favourable of the three
    measure: {kind: pairwise_rate_difference, folder: claims_paper004_outliers, a: [constrained_ransac, constrained_msac, constrained_mlesac], b: [plain_ransac, plain_msac, plain_mlesac]}
    failures: both_estimated
    criterion: {op: "<", value: 0.0, basis: sign, note: "0 against 121 / 109 / 113 in sec. 7.1"}
    units: "synthetic:105:115"
    protocol: [paper004_outliers]
  - id: cloud_error_x
    central: true
    where: "sec. 7.2, hand-held Kinect"
    source: {line: 187, sentence: 3, digest: a667b8389131e9cb}
    claim: the reconstructed cloud's average error in X is 3.75 cm
    shape: mean
    quantity: mean |dx| of the cloud placed with the estimated poses against the same cloud placed with the true ones, in the first camera's axes, per seed (cm)
    measure: {kind: cloud_error, folder: claims_paper004_sequences, method: harris_surf_constrained_graph, column: mean_abs_dx_m}
    failures: chained
    criterion: {op: "<=", value: 3.75, unit: cm, basis: published, note: "sec. 7.2: (3.75 cm, 2.77 cm) hand-held"}
    units: "synthetic:105:115"
    protocol: [paper004_sequences]
  - id: cloud_error_y
    central: true
    where: "sec. 7.2, hand-held Kinect"
    source: {line: 187, sentence: 3, digest: a667b8389131e9cb}
    claim: the reconstructed cloud's average error in Y is 2.77 cm
    shape: mean
    quantity: mean |dy| of the same comparison, per seed (cm)
    measure: {kind: cloud_error, folder: claims_paper004_sequences, method: harris_surf_constrained_graph, column: mean_abs_dy_m}
    failures: chained
    criterion: {op: "<=", value: 2.77, unit: cm, basis: published, note: "sec. 7.2: (3.75 cm, 2.77 cm) hand-held"}
    units: "synthetic:105:115"
    protocol: [paper004_sequences]
  - id: cloud_error_car
    central: false
    where: "sec. 7.2, the car (2.13 cm, 1.85 cm)"
    source: {line: 193, sentence: 3, digest: f497c4a96f1cd61d}
    claim: the car model's average error in X and Y
    untestable: "the car was stitched with Geomagic from layered surround captures; no such recording or tool is here"
  - id: faster_than_ransac
    central: false
    where: "sec. 6"
    source: {line: 154, sentence: 5, digest: 76636b693750f6cb}
    claim: the constrained matches shorten RANSAC's parameter estimation
    shape: paired_difference
    quantity: time per pair (matching and estimation), the constrained matcher minus the plain one with RANSAC, median over the pairs, per seed (ms)
    measure: {kind: pairwise_value_difference, folder: claims_paper004_outliers, a: constrained_ransac, b: plain_ransac, value: ms}
    failures: timed
    criterion: {op: "<", value: 0.0, unit: ms, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: real_time
    central: false
    where: "sec. 7.2"
    source: {line: 187, sentence: 3, digest: a667b8389131e9cb}
    claim: the program computes the camera's position, attitude and point cloud in real time
    shape: mean
    quantity: time per frame, the cell's total (decoding, features, pairs, pose graph) over its frames at 2 threads, per seed (ms)
    measure: {kind: time_per_frame, folder: claims_paper004_sequences, method: harris_surf_constrained_graph}
    failures: timed
    criterion: {op: "<", value: 33.3, unit: ms, reference: 0.0, basis: harness, note: "the paper names no rate (an i5 with 4 GB); the harness takes the Kinect's 30 Hz frame interval"}
    units: "synthetic:105:115"
