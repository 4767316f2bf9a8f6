# Paper 004 (harris_surf_constrained): 3D indoor reconstruction using Kinect sensor with locality
# constraint. Every quantitative claim of sec. 7 (Fig. 5, sec. 7.1, sec. 7.2). Decision rules:
# paper/README.md, "Claims and decision rules". Registered before the test-split runs.
paper: "004"
method: harris_surf_constrained
claims:
  - id: constrained_no_outliers
    central: true
    where: "sec. 7.1, over 80 image pairs"
    claim: with the locality and depth constraints every mismatch is removed
    kind: rate
    quantity: outliers (matches off by more than 3 cm) left per pair by the constrained matcher after RANSAC, with its exact Poisson interval
    criterion: {op: "<=", value: 0.0375, source: "sec. 7.1: 0 outliers in 80 pairs; the paper's own data bound the rate by 3/80 per pair (rule Z)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, tum_fr3_cabinet_keyframes, "synthetic:100:110"]
  - id: constraints_cut_outliers
    central: true
    where: "sec. 7.1: 121 / 109 / 113 outliers for RANSAC / MSAC / MLESAC on plain matches"
    claim: the constraints leave fewer outliers than RANSAC, MSAC and MLESAC on plain matches
    kind: rate
    quantity: outlier rate of the constrained matcher minus the plain one's, for the worst of the three estimators, paired over pairs
    criterion: {op: "<", value: 0.0, source: "sec. 7.1: 0 vs 121 / 109 / 113"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, tum_fr3_cabinet_keyframes, "synthetic:100:110"]
  - id: cloud_error_x
    central: true
    where: "sec. 7.2, hand-held Kinect"
    claim: the reconstructed cloud's average error in X is 3.75 cm
    quantity: mean |dx| of the cloud placed with the estimated poses against the true ones, first camera's axes (cm)
    criterion: {op: "<=", value: 3.75, unit: cm, source: "sec. 7.2: (3.75 cm, 2.77 cm) hand-held"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: cloud_error_y
    central: true
    where: "sec. 7.2, hand-held Kinect"
    claim: the reconstructed cloud's average error in Y is 2.77 cm
    quantity: mean |dy| of the same comparison (cm)
    criterion: {op: "<=", value: 2.77, unit: cm, source: "sec. 7.2: (3.75 cm, 2.77 cm) hand-held"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: cloud_error_car
    central: false
    where: "sec. 7.2, the car (2.13 cm, 1.85 cm)"
    claim: the car model's average error in X and Y
    untestable: "the car was stitched with Geomagic from layered surround captures; no such recording or tool is here"
  - id: faster_than_ransac
    central: false
    where: "abstract and sec. 1 (contribution 1): speed and accuracy at once"
    claim: the constrained matching keeps the computation time low
    kind: timing
    quantity: matching + estimation time per pair, constrained minus plain with RANSAC, median of paired differences (ms)
    criterion: {op: "<=", value: 0.0, unit: ms, source: "abstract: designed against large computational time (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
