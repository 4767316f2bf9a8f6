# Paper 003 (surf_ndt): CPSC601.58 Project: 3D Reconstruction. Every claim of sec. 3.2 and of the results
# (Figs 5-11), each located by the line and sentence of ../shared/papers/003_*.txt it rests on. The paper
# says nothing about baselines, so no claim here is about them. The rules, the units and the intervals:
# docs/claims.md.
paper: "003"
method: surf_ndt
text: 003_8bb338e2ad0af0f6.txt
claims:
  - id: guess_raises_success
    central: true
    where: "sec. 3.2, Figs 6 and 7"
    source: {line: 118, sentence: 1, digest: 3343a67458ee1e6c}
    claim: NDT started from the feature-based guess registers pairs that NDT without it does not
    shape: rate_difference
    quantity: share of pairs within the success bounds, NDT from the feature guess minus NDT from the identity, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper003, a: surf_ndt_feature_guess, b: surf_ndt_identity}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
    protocol: [paper003_ndt_init]
  - id: ndt_refines_guess
    central: true
    where: "sec. 3.2, Figs 5 and 6"
    source: {line: 106, sentence: 2, digest: 880f2dc9c3ea5828}
    claim: least squares over the matches gives decent but not accurately aligned clouds, and NDT from that guess aligns them (central - the pipeline's second half, Fig. 5 against Fig. 6)
    shape: rate_difference
    quantity: share of pairs within the success bounds, NDT from the feature guess minus the feature guess alone, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper003, a: surf_ndt_feature_guess, b: surf_ndt_guess_only}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
    protocol: [paper003_ndt_init]
  - id: homography_removes_bad_matches
    central: false
    where: "sec. 3.2, Figs 3 and 4"
    source: {line: 99, sentence: 4, digest: 65699debf65129fe}
    claim: the RANSAC homography filter removes part of the poor matches (the paper says it does not remove them all) and leaves a more plausible set
    shape: paired_difference
    quantity: share of 3D matches within 3 cm of where the true motion puts them, after the filter minus before it (the feature guess alone, no NDT), median over the pairs both estimated, per seed
    measure: {kind: pair_value_difference, folder: claims_paper003, a: surf_ndt_guess_only, b: surf_ndt_no_filter, value: share_correct_matches}
    failures: both_estimated
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: surf_more_effective_than_sift
    central: false
    where: "sec. 3.2"
    source: {line: 81, sentence: 1, digest: 8c5744748a68dccc}
    claim: SURF features are more effective than SIFT for this application
    shape: rate_difference
    quantity: share of pairs within the success bounds, the pipeline with SURF minus the same with OpenCV's 2D SIFT, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper003, a: surf_ndt_feature_guess, b: surf_ndt_sift}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: icp_needs_strong_initial
    central: false
    where: "sec. 3.2"
    source: {line: 112, sentence: 2, digest: 286c63a47b59f409}
    claim: ICP needs a strong initial alignment estimate
    shape: rate_difference
    quantity: share of pairs within the success bounds, ICP from the feature guess minus ICP from the identity, over the same pairs, per seed
    measure: {kind: pair_success_difference, folder: claims_paper003, a: surf_ndt_icp_guess, b: surf_ndt_icp_identity}
    failures: not_in_bounds
    criterion: {op: ">", value: 0.0, basis: sign, note: "the paper gives no number"}
    units: "synthetic:105:115"
  - id: ndt_slow
    central: false
    where: "sec. 3.2"
    source: {line: 112, sentence: 4, digest: eeeb9654c119663a}
    claim: NDT is slow to converge (the paper's "several seconds" are of its own, unstated machine and clouds, and are not compared)
    shape: timing_ratio
    quantity: NDT's mean time per pair over the slowest other stage's mean time per pair or per frame (decoding the images left out), per seed
    measure: {kind: stage_ratio, folder: claims_paper003, method: surf_ndt_feature_guess, stage: ms_per_pair.ndt}
    failures: timed
    criterion: {op: ">", value: 1.0, basis: sign, note: "slow read as the slowest stage of the pipeline: a ratio above 1"}
    units: "synthetic:105:115"
  - id: mesh_fig8
    central: false
    where: "sec. 3.3, Fig. 8"
    source: {line: 126, sentence: 1, digest: 877e4fbf2f806c70}
    claim: the merged cloud meshed by nearest-neighbour triangulation
    untestable: "Fig. 8 is a picture with no measured quantity; the mesh is written (maps/*_mesh.ply) and its distance to the true surface is reported, not judged"
