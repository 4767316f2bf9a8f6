# Paper 003 (surf_ndt): CPSC601.58 Project: 3D Reconstruction. Every quantitative claim of its results
# (Figs 6-11). Decision rules: paper/README.md, "Claims and decision rules". Registered before the
# test-split runs.
paper: "003"
method: surf_ndt
claims:
  - id: guess_raises_success
    central: true
    where: "Figs 6 and 7"
    claim: NDT started from the feature-based guess registers pairs that NDT from identity does not, more so as the baseline grows
    kind: rate
    quantity: pairs within the success bounds, NDT from the feature guess minus NDT from identity, paired over the same pairs (share)
    criterion: {op: ">", value: 0.0, source: "Figs 6-7: the guided NDT aligns where the unguided one does not (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, tum_fr3_cabinet_keyframes, "synthetic:100:110"]
  - id: guess_helps_at_large_baselines
    central: false
    where: "Fig. 7"
    claim: the gain is largest at the widest baselines
    kind: rate
    quantity: the same difference at stride 20 minus at stride 1 on fr1/xyz
    criterion: {op: ">", value: 0.0, source: "Fig. 7 (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339]
  - id: homography_removes_bad_matches
    central: false
    where: "Figs 9-11"
    claim: the RANSAC homography filter turns a bad match set into a reduced, correct one
    kind: rate
    quantity: share of matches within 3 cm of their true position after the filter minus before it, median over pairs
    criterion: {op: ">", value: 0.0, source: "Figs 9-11 (no number given: the sign is the claim)"}
    datasets: ["tum_fr1_xyz[120:240]", tum_fr1_xyz_240_339, "synthetic:100:110"]
  - id: mesh_fig8
    central: false
    where: "Fig. 8"
    claim: the merged cloud meshed by nearest-neighbour triangulation
    untestable: "Fig. 8 is a picture with no measured quantity; the mesh is written (maps/*_mesh.ply) and its distance to the true surface is reported, not judged"
