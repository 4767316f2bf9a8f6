# Paper 002 (sift_projection): 3D Indoor Mapping Using a RGB-D Camera System. Every quantitative claim
# of sec. 3 (Figs 10-11, Table 1). Decision rules: paper/README.md, "Claims and decision rules".
# Registered before the test-split runs.
paper: "002"
method: sift_projection
claims:
  - id: width_7m
    central: true
    where: "sec. 3.5, Table 1, 7 m walls"
    claim: wall-to-wall widths of the reconstructed 7 m room measured at ten places
    quantity: mean absolute width error over the ten places, published pipeline (% of the real width)
    criterion: {op: "<=", value: 0.87, unit: "%", source: "Table 1: its ten 7 m measurements have a mean absolute error of 6.1 cm = 0.87%"}
    datasets: ["synthetic:100:110"]
  - id: width_10m
    central: true
    where: "sec. 3.5, Table 1, 10 m walls"
    claim: the same for the 10 m walls
    quantity: mean absolute width error over the ten places, published pipeline (% of the real width)
    criterion: {op: "<=", value: 0.41, unit: "%", source: "Table 1: its ten 10 m measurements have a mean absolute error of 4.1 cm = 0.41%"}
    datasets: ["synthetic:100:110"]
  - id: measured_error_0023
    central: false
    where: "sec. 3.5, the sentence before Table 1"
    claim: the measured error is 0.023%
    quantity: absolute error of the mean width, both walls pooled (% of the real width)
    criterion: {op: "<=", value: 0.023, unit: "%", source: "sec. 3.5 (Table 1's own means give +0.10% and -0.03%: the sentence's figure is not derivable from the table)"}
    datasets: ["synthetic:100:110"]
  - id: depth_check_keeps_half
    central: false
    where: "sec. 3.3, Figs 10 and 11"
    claim: of the descriptor matches (over 200) just over 100 keep a valid depth
    kind: rate
    quantity: share of descriptor matches kept by the depth check, median over pairs
    criterion: {op: "within", lower: 0.4, upper: 0.6, source: "Figs 10-11: about 100 of about 200 (0.5); band: rule E"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
