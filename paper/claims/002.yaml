# Paper 002 (sift_projection): 3D Indoor Mapping Using a RGB-D Camera System. Every claim of sec. 3 (Figs
# 10-11, Table 1) and its discussion, each located by the line (and sentence) of ../shared/papers/002_*.txt
# it rests on. The rules, the units and the intervals: docs/claims.md.
paper: "002"
method: sift_projection
text: 002_71c7a4ce1528f330.txt
claims:
  - id: width_7m
    central: true
    where: "sec. 3.5, Table 1, the 7 m walls"
    source: {line: 228, last_line: 237, digest: 8238849177cc78fb}
    claim: wall-to-wall widths of the reconstructed room, measured at ten places, are close to the real 7 m
    shape: mean
    quantity: mean absolute width error over the measured places of the 7 m walls, the published pipeline, per seed (% of 7 m)
    measure: {kind: room_width_error, folder: claims_paper002, method: sift_projection, real_m: 7}
    failures: unmeasured_leave
    criterion: {op: "<=", value: 0.87, unit: "%", basis: published, note: "Table 1's ten 7 m measurements are off by 6.1 cm on average, 0.87% of 7 m"}
    units: "synthetic:105:115"
    protocol: [paper002_table1]
  - id: width_10m
    central: true
    where: "sec. 3.5, Table 1, the 10 m walls"
    source: {line: 228, last_line: 237, digest: 8238849177cc78fb}
    claim: the same for the 10 m walls
    shape: mean
    quantity: mean absolute width error over the measured places of the 10 m walls, the published pipeline, per seed (% of 10 m)
    measure: {kind: room_width_error, folder: claims_paper002, method: sift_projection, real_m: 10}
    failures: unmeasured_leave
    criterion: {op: "<=", value: 0.41, unit: "%", basis: published, note: "Table 1's ten 10 m measurements are off by 4.1 cm on average, 0.41% of 10 m"}
    units: "synthetic:105:115"
    protocol: [paper002_table1]
  - id: measured_error_0023
    central: false
    where: "sec. 3.5, the sentence before Table 1"
    source: {line: 192, sentence: 2, digest: b1dab3c6c5e52d90}
    claim: the measured error is 0.023%
    shape: mean
    quantity: absolute error of the summed widths over the sum of the real widths, both walls pooled, per seed (%)
    measure: {kind: room_width_error, folder: claims_paper002, method: sift_projection, statistic: pooled}
    failures: unmeasured_leave
    criterion: {op: "<=", value: 0.023, unit: "%", basis: published, note: "sec. 3.5 prints 0.023%; Table 1 gives it by pooling both walls, (70.07 + 99.97 - 170) / 170 = 0.0235%, printed truncated"}
    units: "synthetic:105:115"
  - id: depth_check_keeps_half
    central: false
    where: "sec. 3.3, Figs 10 and 11"
    source: {line: 163, sentence: 7, digest: 553a5d5206e3a8dc}
    claim: of the descriptor matches (over 200) just over 100 keep a valid depth
    shape: rate
    quantity: share of the descriptor matches the depth check keeps, median over a seed's pairs
    measure: {kind: pair_ratio_median, folder: claims_paper002, method: sift_projection, num: count.matches_with_depth, den: count.matches_descriptor}
    failures: unmeasured_leave
    criterion: {op: within, lower: 0.4, upper: 0.6, reference: 0.5, basis: harness, note: "about 100 of about 200 (0.5) in the paper's one illustrated pair; the band of 20% of it is the harness's"}
    units: "synthetic:105:115"
  - id: suits_kinect_better_than_ransac_icp
    central: false
    where: "sec. 3.5, the discussion after Table 1"
    source: {line: 241, sentence: 4, digest: e5bcddf09fef316b}
    claim: the method suits noisy Kinect data better than concatenating clouds by RANSAC and ICP on the 3D data alone (its [12])
    shape: rate_difference
    quantity: share of pairs within the success bounds, the published pipeline minus Open3D's FPFH + RANSAC + ICP, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper002, a: sift_projection, b: open3d_fpfh_ransac_icp}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: valuable_in_time
    central: false
    where: "sec. 3.5, the discussion after Table 1"
    source: {line: 239, sentence: 1, digest: dbec0866949e261e}
    claim: the method is valuable in time taken (and reliability, the claim above); of the two methods the paragraph names, only [12]'s RANSAC and ICP on 3D data is here, so the time is compared with it
    shape: timing_ratio
    quantity: time per frame (the cell's total over its frames, 1 thread), the published pipeline over Open3D's FPFH + RANSAC + ICP, per seed
    measure: {kind: time_ratio, folder: claims_paper002, a: sift_projection, b: open3d_fpfh_ransac_icp}
    failures: timed
    criterion: {op: "<", value: 1.0, basis: sign, note: "the paper gives no number: a ratio below 1"}
    units: "synthetic:105:115"
