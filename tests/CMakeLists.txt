include(GoogleTest)

# One test binary per layer, each linking only its layer: a change to the metrics rebuilds and runs the
# harness tests in seconds, without linking PCL, Open3D or CGAL.
include(${CMAKE_CURRENT_SOURCE_DIR}/harness_tests.cmake)
# The claims engine's tests and the coverage simulation run in the Release binary only (not under the sanitizers:
# the simulation's two million draws would take minutes there).
add_executable(rgbd_tests_harness ${RGBD_HARNESS_TESTS} test_claim_coverage.cpp test_claims_engine.cpp test_scale_table.cpp)
target_link_libraries(rgbd_tests_harness PRIVATE rgbd_runner rgbd_report GTest::gtest_main)

add_executable(rgbd_tests_blocks
  test_estimate.cpp
  test_ransac.cpp
  test_icp.cpp
  test_fuse_map.cpp
  test_surf.cpp
  test_pose_graph.cpp
  test_linear_knn.cpp
)
# synth: test textures; Open3D: the pose graph's reference (its GlobalOptimization)
target_link_libraries(rgbd_tests_blocks PRIVATE rgbd_blocks rgbd_synth Open3D::Open3D GTest::gtest_main)

add_executable(rgbd_tests_methods
  test_adding_a_method.cpp
  test_check.cpp
  test_registry.cpp
  test_runner.cpp
  test_bad_input.cpp
  test_sift_projection.cpp
  test_sift_fpfh_icp.cpp
  test_surf_ndt.cpp
  test_baselines.cpp
  test_harris_surf_constrained.cpp
  test_resume.cpp
  test_cluster.cpp
  test_bad_input_matrix.cpp
  test_streamed_frames.cpp
)
target_link_libraries(rgbd_tests_methods PRIVATE rgbd_methods rgbd_meshing rgbd_runner rgbd_report GTest::gtest_main)

add_executable(rgbd_tests_analysis
  test_meshing.cpp
  test_room_width.cpp
  test_cloud_error.cpp
  test_time_offset.cpp
  test_micp.cpp
  test_map_fusion.cpp
  test_mesh_review.cpp
  test_realism.cpp
)
target_link_libraries(rgbd_tests_analysis PRIVATE rgbd_analysis GTest::gtest_main)

# Each TEST is its own CTest test, so `ctest -j` spreads them over the cores. Label `quick`: the binaries
# whose every test took under 1.5 s in a fresh-clone CI run (harness, blocks); `ctest -L quick` is the
# developer's loop, plain `ctest` (what CI runs) runs everything.
include(${CMAKE_SOURCE_DIR}/cmake/fast_link.cmake)
rgbd_fast_link(rgbd_tests_harness rgbd_tests_blocks rgbd_tests_methods rgbd_tests_analysis)
# The allocator settings the experiments run under (experiments/*.yaml `allocator:`: freed memory kept
# instead of returned to the kernel after each large frame buffer). Without them the kernel's page faults
# were 9-12% of the longest tests' time (measured, both ways back to back). Results do not depend on it.
set(test_allocator "GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold=33554432")
foreach(binary rgbd_tests_harness rgbd_tests_blocks rgbd_tests_methods rgbd_tests_analysis)
  rgbd_unity(${binary} 7)
  set(properties TIMEOUT 600 ENVIRONMENT "${test_allocator}")
  if(binary STREQUAL "rgbd_tests_harness" OR binary STREQUAL "rgbd_tests_blocks")
    list(APPEND properties LABELS quick)
  endif()
  gtest_discover_tests(${binary} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endforeach()

# The layers: no upward include, no upward link (and the checker catches a planted violation).
add_test(NAME layering.includes_and_links
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers)
set_tests_properties(layering.includes_and_links PROPERTIES PASS_REGULAR_EXPRESSION "layering: PASS")
add_test(NAME layering.catches_a_violation
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
set_tests_properties(layering.catches_a_violation PROPERTIES PASS_REGULAR_EXPRESSION "self-test: PASS")
add_test(NAME layering.architecture_document COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_architecture_doc.py)
set_tests_properties(layering.architecture_document PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
# No function over 80 lines in the runner, reports, analyses and CLI (the longer ones listed may only shrink).
add_test(NAME layering.function_length
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/function_length.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layering.function_length PROPERTIES PASS_REGULAR_EXPRESSION "function length: PASS")
# The C++ sources against .clang-format (Debian's clang-format 14): fails on any unformatted file; its
# self-test plants one.
add_test(NAME format.clang_format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format_check.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES PASS_REGULAR_EXPRESSION "format check: PASS" SKIP_RETURN_CODE 77)
add_test(NAME format.clang_format_catches_a_planted_file COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format_check.sh --self-test)
set_tests_properties(format.clang_format_catches_a_planted_file PROPERTIES PASS_REGULAR_EXPRESSION "format self-test: PASS"
                     SKIP_RETURN_CODE 77)
add_test(NAME layering.function_length_catches_a_long_one COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/function_length.py --self-test)
set_tests_properties(layering.function_length_catches_a_long_one PROPERTIES PASS_REGULAR_EXPRESSION "self-test: PASS")

# Fair inputs: a method that reads ground truth from its frame does not compile. The file is built on
# demand; the test passes only on the compiler's "no member" error, so any other failure fails it. Its
# control (the same file reading only sensor data) must compile.
add_library(method_reads_truth OBJECT EXCLUDE_FROM_ALL compile_fail/method_reads_truth.cpp)
target_link_libraries(method_reads_truth PRIVATE rgbd_method)
target_compile_definitions(method_reads_truth PRIVATE READ_TRUTH=1)
add_library(method_reads_sensor OBJECT EXCLUDE_FROM_ALL compile_fail/method_reads_truth.cpp)
target_link_libraries(method_reads_sensor PRIVATE rgbd_method)
add_test(NAME fair_inputs.method_reading_truth_does_not_compile
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target method_reads_truth)
set_tests_properties(fair_inputs.method_reading_truth_does_not_compile PROPERTIES
                     PASS_REGULAR_EXPRESSION "has no member named [^ ]*gt_pose")
add_test(NAME fair_inputs.the_same_method_reading_sensor_data_compiles
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target method_reads_sensor)

# The command line as a user types it.
add_test(NAME cli.methods COMMAND rgbd-bench methods)
set_tests_properties(cli.methods PROPERTIES PASS_REGULAR_EXPRESSION "sift_projection")
add_test(NAME cli.unknown_method COMMAND rgbd-bench run --method no_such_method --dataset . --output ${CMAKE_BINARY_DIR}/cli_tmp)
set_tests_properties(cli.unknown_method PROPERTIES PASS_REGULAR_EXPRESSION "unknown method 'no_such_method'; registered: ")
add_test(NAME cli.missing_dataset COMMAND rgbd-bench run --quiet --method sift_projection --dataset /nonexistent/seq
         --output ${CMAKE_BINARY_DIR}/cli_missing)
set_tests_properties(cli.missing_dataset PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/seq: not found")
add_test(NAME cli.localise_method_needs_a_results_dataset
         COMMAND rgbd-bench localise ${CMAKE_CURRENT_SOURCE_DIR} --method micp_gate)
set_tests_properties(cli.localise_method_needs_a_results_dataset PROPERTIES
                     PASS_REGULAR_EXPRESSION "config error: localise --method picks a micp entry")
# Any exception ends as one line and a documented exit code (README, "Exit codes"): a results folder
# that cannot be created is a file error (1), not a std::terminate.
add_test(NAME cli.unwritable_output_is_one_line
         COMMAND rgbd-bench run --quiet --method sift_projection --dataset ${CMAKE_CURRENT_SOURCE_DIR} --output /dev/null/results)
set_tests_properties(cli.unwritable_output_is_one_line PROPERTIES
                     PASS_REGULAR_EXPRESSION "file error: .*/dev/null/results.*is the folder writable")
add_test(NAME cli.generate_and_run COMMAND sh -c
  "$<TARGET_FILE:rgbd-bench> generate --output ${CMAKE_BINARY_DIR}/cli_gen --scene room-4x5 --frames 4 --seed 2 && \
   $<TARGET_FILE:rgbd-bench> run --quiet --method sift_projection --param estimator=rigid --dataset ${CMAKE_BINARY_DIR}/cli_gen \
     --output ${CMAKE_BINARY_DIR}/cli_run && test -s ${CMAKE_BINARY_DIR}/cli_run/report.md && \
   $<TARGET_FILE:rgbd-bench> report ${CMAKE_BINARY_DIR}/cli_run")
set_tests_properties(cli.generate_and_run PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*report.md")

# ATE / RPE digit for digit against an independent numpy implementation of the rules in docs/metrics.md.
add_test(NAME metrics.cross_check_numpy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference/cross_check.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/cross_check)
set_tests_properties(metrics.cross_check_numpy PROPERTIES SKIP_RETURN_CODE 77)

# Same numbers on every machine: micp on fr1/xyz and the template's PCL ICP give their committed
# trajectories byte for byte with OpenCV's dispatch capped below AVX, the reference BLAS/LAPACK, and 1 thread.
add_test(NAME determinism.machine_independent_trajectories
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/machine_independence.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/machine_independence)
set_tests_properties(determinism.machine_independent_trajectories PROPERTIES PASS_REGULAR_EXPRESSION "PASS" SKIP_RETURN_CODE 77 TIMEOUT 600)

# The JSON the scripts read instead of scraping the text listing.
add_test(NAME cli.methods_and_schema_json COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_json.py $<TARGET_FILE:rgbd-bench>)
set_tests_properties(cli.methods_and_schema_json PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
# results/SCHEMA.md is generated from the declared schema and must be current.
add_test(NAME schema.document_is_current
         COMMAND sh -c "$<TARGET_FILE:rgbd-bench> schema | diff -u ${CMAKE_SOURCE_DIR}/results/SCHEMA.md - && echo CURRENT")
set_tests_properties(schema.document_is_current PROPERTIES PASS_REGULAR_EXPRESSION "CURRENT")

# Resumable experiments: a run killed midway and re-run ends with the tables of an uninterrupted one.
add_test(NAME cli.resume_after_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/resume_after_kill)
set_tests_properties(cli.resume_after_kill PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# Slurm job arrays: a single-node Slurm on localhost runs an experiment's cells as an array;
# the merged tables equal a local run's. Skipped (77) without root or slurm-wlm, except under CI=true.
add_test(NAME cli.slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/slurm_array)
set_tests_properties(cli.slurm_array PROPERTIES PASS_REGULAR_EXPRESSION "PASS" SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME cli.room_width_needs_maps COMMAND rgbd-bench room-width ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.room_width_needs_maps PROPERTIES PASS_REGULAR_EXPRESSION "no fused maps \\(maps/\\*.ply\\)")
add_test(NAME cli.cloud_error_needs_trajectories COMMAND rgbd-bench cloud-error ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.cloud_error_needs_trajectories PROPERTIES PASS_REGULAR_EXPRESSION "no trajectories \\(trajectories/\\*.txt\\)")
add_test(NAME cli.time_offset_rejects_a_bad_range COMMAND rgbd-bench time-offset ${CMAKE_CURRENT_SOURCE_DIR} --step 0)
set_tests_properties(cli.time_offset_rejects_a_bad_range PROPERTIES PASS_REGULAR_EXPRESSION "need --step > 0 and --from <= --to")
add_test(NAME cli.time_offset_needs_trajectories COMMAND rgbd-bench time-offset ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.time_offset_needs_trajectories PROPERTIES PASS_REGULAR_EXPRESSION "no trajectories \\(trajectories/\\*.txt\\)")

# The reproduction report from a partial results root: tables included with their source,
# quoted numbers read from the files, missing files reported in the text.
add_test(NAME reproduce.report_from_partial_results COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduction_report.py)
set_tests_properties(reproduce.report_from_partial_results PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# The claims registry (paper/claims/*.yaml, docs/claims.md): every entry valid, every unit on the test split,
# every source's digest that of the paper's text (skipped visibly without ../shared/papers, failing under
# CI=true); and the committed decisions (results/claims/) are what the engine gives from the committed runs.
add_test(NAME claims.registry_and_sources
         COMMAND rgbd-bench claims --check --registry ${CMAKE_SOURCE_DIR}/paper/claims --papers ${CMAKE_SOURCE_DIR}/../shared/papers)
set_tests_properties(claims.registry_and_sources PROPERTIES PASS_REGULAR_EXPRESSION " 0 problems")
add_test(NAME claims.decisions_recompute COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/claims_recompute.sh $<TARGET_FILE:rgbd-bench>
                                                 ${CMAKE_BINARY_DIR}/claims_recompute)
set_tests_properties(claims.decisions_recompute PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# The report's prose carries no literal measurement (a planted one is caught), and its staleness check
# flags a reference run whose declared source folders changed after its revision.
add_test(NAME reproduce.prose_has_no_literal_measurement COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report_prose.py)
set_tests_properties(reproduce.prose_has_no_literal_measurement PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME reproduce.staleness_follows_the_sources COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_staleness.py)
set_tests_properties(reproduce.staleness_follows_the_sources PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME scripts.markdown_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_markdown.py)
set_tests_properties(scripts.markdown_tables PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
# scripts/reproduce.py reruns a step only when its results are no longer what the code gives.
add_test(NAME reproduce.reuses_only_current_steps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_reuse.py)
set_tests_properties(reproduce.reuses_only_current_steps PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME reproduce.time_outside_cells COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_outside.py)
set_tests_properties(reproduce.time_outside_cells PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# Every committed reference run was made at a clean revision (tuning records: history, read by no report).
add_test(NAME reproduce.reference_runs_are_clean COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_results_clean.py)
set_tests_properties(reproduce.reference_runs_are_clean PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# scripts/trajectories.py: the pose-by-pose diff that proves a change keeps the trajectories.
add_test(NAME scripts.trajectory_diff COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_trajectories.py)
set_tests_properties(scripts.trajectory_diff PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# scripts/motion_scale.py on a trajectory whose every motion is shrunk to 90%.
# Issue 38's tune-split rule for the Kinect effects, on planted per-pair errors.
add_test(NAME scripts.kinect_effects_rule COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_kinect_effects_tuning.py)
set_tests_properties(scripts.kinect_effects_rule PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
# Every committed agreement.md recomputes byte for byte from its committed pairs.
add_test(NAME realism.agreement_reports_recompute
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/agreement_golden.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/agreement_golden)
set_tests_properties(realism.agreement_reports_recompute PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
# The desk path's speed and the lens blur: their tune-split rules, on planted errors and realism tables.
add_test(NAME scripts.kinect_speed_optics_rule COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_kinect_speed_optics.py)
set_tests_properties(scripts.kinect_speed_optics_rule PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME scripts.motion_scale_known_shrink COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_motion_scale.py)
set_tests_properties(scripts.motion_scale_known_shrink PROPERTIES PASS_REGULAR_EXPRESSION "shrunk 0.900 / 0.900: ok")

# Readable plots: a diverged trajectory does not stretch the axes beyond the truth's extent.
add_test(NAME plots.axis_limits_with_a_diverged_method COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_limits.py)
set_tests_properties(plots.axis_limits_with_a_diverged_method PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# The main job at its quick profile: every method of experiments/default.yaml, its report,
# plots and leaderboard (whose ATEs must be runs.csv's).
add_test(NAME main_job.quick COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_main_job.py
         $<TARGET_FILE:rgbd-bench> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(main_job.quick PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME cli.leaderboard_without_runs_is_one_line COMMAND rgbd-bench leaderboard ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.leaderboard_without_runs_is_one_line PROPERTIES PASS_REGULAR_EXPRESSION "no runs.csv")

# The review page (report.html, docs/review-page.md): web/'s packages from its lockfile, the committed bundle
# rebuilt from them byte for byte, and the page in Debian's Chromium on a fresh two-method folder (no console
# error, no request, summary.json's numbers, sorting, drawn views, linked cameras, the heatmap; a planted
# console error and planted unlinked cameras must each fail it). Skipped without npm or Chromium, except
# under CI=true.
add_test(NAME cli.report_page_says_what_is_missing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_page_bad_input.sh $<TARGET_FILE:rgbd-bench>
                 ${CMAKE_BINARY_DIR}/report_page_bad_input)
set_tests_properties(cli.report_page_says_what_is_missing PROPERTIES PASS_REGULAR_EXPRESSION "PASS" LABELS quick)
add_test(NAME web.npm_ci
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web.sh npm-ci ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/web)
add_test(NAME web.bundle_matches_lockfile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web.sh bundle ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/web)
add_test(NAME web.review_page_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web.sh browser ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/web
                 $<TARGET_FILE:rgbd-bench>)
set_tests_properties(web.npm_ci PROPERTIES FIXTURES_SETUP web_modules)
set_tests_properties(web.bundle_matches_lockfile web.review_page_in_chromium PROPERTIES FIXTURES_REQUIRED web_modules)
set_tests_properties(web.npm_ci web.bundle_matches_lockfile web.review_page_in_chromium PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" SKIP_RETURN_CODE 77 TIMEOUT 120)

# The script and command-line checks that took under 2.5 s in a fresh-clone CI run join `ctest -L quick`.
set_tests_properties(
  layering.includes_and_links layering.catches_a_violation layering.function_length
  layering.function_length_catches_a_long_one layering.architecture_document fair_inputs.method_reading_truth_does_not_compile
  fair_inputs.the_same_method_reading_sensor_data_compiles cli.methods cli.unknown_method cli.missing_dataset
  cli.localise_method_needs_a_results_dataset cli.unwritable_output_is_one_line cli.methods_and_schema_json
  schema.document_is_current cli.room_width_needs_maps cli.cloud_error_needs_trajectories
  cli.time_offset_rejects_a_bad_range cli.time_offset_needs_trajectories reproduce.report_from_partial_results
  claims.registry_and_sources claims.decisions_recompute reproduce.prose_has_no_literal_measurement
  reproduce.staleness_follows_the_sources reproduce.reuses_only_current_steps reproduce.time_outside_cells scripts.markdown_tables reproduce.reference_runs_are_clean scripts.trajectory_diff
  scripts.motion_scale_known_shrink plots.axis_limits_with_a_diverged_method
  cli.leaderboard_without_runs_is_one_line
  PROPERTIES LABELS quick)

# Methods from outside the tree (docs/external-methods.md): test plug-ins built as shared libraries, the
# subprocess protocol's failure isolation, the Python example against the C++ baseline, and the
# installed package building examples/plugin_icp out of tree.
foreach(name template_plugin crash_plugin bad_abi_plugin noop_plugin)
  add_library(rgbd_${name} MODULE external/${name}.cpp)
  set_target_properties(rgbd_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
endforeach()
target_link_libraries(rgbd_template_plugin PRIVATE rgbd_methods)
target_link_libraries(rgbd_crash_plugin PRIVATE rgbd_method)
target_link_libraries(rgbd_bad_abi_plugin PRIVATE rgbd_method)
target_link_libraries(rgbd_noop_plugin PRIVATE rgbd_method)
add_test(NAME external.plugin_and_subprocess_methods
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external_methods.sh $<TARGET_FILE:rgbd-bench> ${CMAKE_BINARY_DIR}/plugins
                 ${CMAKE_BINARY_DIR}/external_methods)
set_tests_properties(external.plugin_and_subprocess_methods PROPERTIES PASS_REGULAR_EXPRESSION "PASS" TIMEOUT 300)
add_test(NAME external.python_open3d_equals_the_cpp_baseline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/external_methods_python.sh $<TARGET_FILE:rgbd-bench>
                 ${CMAKE_BINARY_DIR}/external_python)
set_tests_properties(external.python_open3d_equals_the_cpp_baseline PROPERTIES PASS_REGULAR_EXPRESSION "PASS"
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME external.installed_package_builds_a_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/installed_package)
set_tests_properties(external.installed_package_builds_a_plugin PROPERTIES PASS_REGULAR_EXPRESSION "PASS" TIMEOUT 600)

# The scripts ask this build's rgbd-bench (its plan, floors and statistics), not whichever binary sits in
# build/.
# Their decoded frames and synthetic sequences go to a cache in the build folder, never the user's own.
get_property(script_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${script_tests} APPEND PROPERTY ENVIRONMENT "RGBD_BENCH=$<TARGET_FILE:rgbd-bench>"
             "RGBD_BENCH_CACHE=${CMAKE_BINARY_DIR}/cache")
