# Paper 001 (micp): An MICP Algorithm for 3D Map Reconstruction Based on 3D Cloud Information of Landmarks.
# Every claim of sec. I, sec. III (Tables I and II, Fig. 13) and sec. IV, each located by the line and
# sentence of ../shared/papers/001_*.txt it rests on. The rules, the units and the intervals: docs/claims.md.
paper: "001"
method: micp
text: 001_b2917905b1bd2ac5.txt
claims:
  - id: localisation_standard_light
    central: true
    where: "sec. III.C, Table I"
    source: {line: 233, sentence: 1, digest: 00a2042a7b6d931d}
    claim: trilateration from three SURF-recognised landmarks puts the robot close to its surveyed position in standard light
    untestable: "Table I prints coordinates and distances without a unit, and no single unit reconciles them (case 1's computed position lies 863 units from landmark A, whose printed distance is 2700), so its differences give no error to compare a measured one with"
  - id: localisation_low_light
    central: true
    where: "sec. III.C, Table II"
    source: {line: 233, sentence: 2, digest: 688fa901676878de}
    claim: the same localisation holds in low light
    untestable: "Table II prints the same unitless figures as Table I: no error to compare with"
  - id: light_does_not_matter
    central: false
    where: "sec. III.C, under Tables I and II"
    source: {line: 233, sentence: 4, digest: 6bcd58b260b0a811}
    claim: the light level does not really affect the positioning while the landmarks are in view
    shape: rate_difference
    quantity: share of frames localised from three recognised landmarks, low light (0.35) minus standard light, the same path, per seed
    measure: {kind: localised_share_difference, folder: claims_paper001, a: robot_low_, b: robot_standard_}
    failures: unmeasured_leave
    criterion: {op: within, lower: -0.1, upper: 0.1, reference: 0.0, basis: harness, note: "Tables I and II localise the same three cases (a difference of 0) and give no tolerance: the band of 0.1 is the harness's"}
    units: "synthetic:105:115"
  - id: gate_improves_map
    central: true
    where: "sec. II.C.3 and sec. IV"
    source: {line: 295, sentence: 2, digest: 9b0a0949fb1faec3}
    claim: rejecting the clouds whose ICP fitness exceeds 0.01 improves the map
    shape: paired_difference
    quantity: ATE with the fitness gate minus without it, standard light, per seed (cm)
    measure: {kind: ate_difference, folder: claims_paper001, a: micp, b: micp_no_gate, datasets: robot_standard_}
    failures: chained
    criterion: {op: "<", value: 0.0, unit: cm, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
    protocol: [paper001_micp]
  - id: landmarks_improve_merging
    central: true
    where: "sec. I; sec. IV"
    source: {line: 32, sentence: 5, digest: 35dda4a59741f6bf}
    claim: the transformation computed from the landmark-based robot position and the heading makes the cloud merging more accurate (central - it is the algorithm the title names, the contribution sec. I states and the conclusion repeats, line 295)
    shape: paired_difference
    quantity: ATE of micp minus that of micp without landmarks (heading and ICP only), standard light, per seed (cm)
    measure: {kind: ate_difference, folder: claims_paper001, a: micp, b: micp_landmark_free, datasets: robot_standard_}
    failures: chained
    criterion: {op: "<", value: 0.0, unit: cm, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
    protocol: [paper001_micp]
  - id: filtered_cloud_size
    central: false
    where: "sec. III.B"
    source: {line: 178, sentence: 2, digest: 2382329ac3dd1ca2}
    claim: after filtering, and a second filtering where needed, every cloud has fewer than 50 000 points
    shape: rate
    quantity: share of frames whose filtered cloud has fewer than 50 000 points, per seed
    measure: {kind: frame_share_below, folder: claims_paper001, method: micp, column: keypoints, below: 50000}
    failures: unmeasured_leave
    criterion: {op: ">", value: 0.95, reference: 1.0, basis: harness, note: "sec. III.B proposes clouds below 50 000 points with a second filtering for the rest, so all of them; the 5% allowance is the harness's"}
    units: "synthetic:105:115"
