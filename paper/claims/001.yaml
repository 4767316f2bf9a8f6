# Paper 001 (micp): An MICP Algorithm for 3D Map Reconstruction Based on 3D Cloud Information of
# Landmarks. Every quantitative claim of sec. III (Tables I and II, Fig. 13) and sec. IV.
# Decision rules: paper/README.md, "Claims and decision rules". Registered before the test-split runs.
paper: "001"
method: micp
claims:
  - id: localisation_standard_light
    central: true
    where: "sec. III.C, Table I"
    claim: trilateration from three SURF-recognised landmarks puts the robot close to its surveyed position in standard light
    quantity: mean position error over the localised frames (cm)
    criterion: {op: "<=", value: 6.4, unit: cm, source: "Table I: the largest of its three cases, 64.0 in the table's units (mm; distances of 2-4.5 m in a 4.8 m room), which the paper presents as a success"}
    datasets: ["synthetic:100:110"]
  - id: localisation_low_light
    central: true
    where: "sec. III.C, Table II"
    claim: the same localisation holds in low light
    quantity: mean position error over the localised frames, low light (cm)
    criterion: {op: "<=", value: 6.4, unit: cm, source: "Table II prints the same three cases as Table I: largest 64.0 mm"}
    datasets: ["synthetic:100:110"]
  - id: light_does_not_matter
    central: false
    where: "sec. III.C, the text under Tables I and II"
    claim: the light level does not really affect the positioning
    kind: rate
    quantity: share of frames localised from >= 3 landmarks, low light minus standard light
    criterion: {op: "within", lower: -0.1, upper: 0.1, source: "Tables I and II localise the same three cases (difference 0); band: rule E"}
    datasets: ["synthetic:100:110"]
  - id: gate_improves_map
    central: true
    where: "sec. II.C.3 and sec. IV"
    claim: rejecting clouds whose ICP fitness exceeds 0.01 improves the map
    quantity: ATE with the fitness gate minus without it, paired over seeds (cm)
    criterion: {op: "<", value: 0.0, unit: cm, source: "sec. IV: the gate eliminates unsuitable clouds (no number given: the sign is the claim)"}
    datasets: ["synthetic:100:110", "tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339]
  - id: filtered_cloud_size
    central: false
    where: "sec. III.B"
    claim: after filtering (and the second filtering where needed) a cloud has fewer than 50 000 points
    kind: rate
    quantity: share of frames whose filtered cloud has fewer than 50 000 points
    criterion: {op: ">=", value: 0.95, source: "sec. III.B: the size the method is designed for; 5% allowance: rule E"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
