find_package(GTest REQUIRED)
include(GoogleTest)

# The tests mirror src/: tests/<stage>/ holds the tests of src/<stage>/ (model: dynamics, the
# rollout, the yardstick), support/ the helpers they share, data/ their input files, figures/
# the figure scripts' checks, scripts/ the include graph's and fuzz/ the libFuzzer targets. One executable per test file or
# per stage (a stage's files of one idea each); every TEST becomes its own ctest entry.
function(iceplan_add_gtest name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_include_directories(${name} SYSTEM PRIVATE ${CMAKE_SOURCE_DIR}/third_party/ipopt-3.11.9/include/coin)
  target_compile_options(${name} PRIVATE ${ICEPLAN_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    ICEPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ICEPLAN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    ICEPLAN_CLI_PATH="$<TARGET_FILE:iceplan>")
  # Imported targets' headers are system headers: Ipopt's warnings stay out of our build.
  target_link_libraries(${name} PRIVATE iceplan_core PkgConfig::IPOPT GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# ---- the stages' floors ----------------------------------------------------------------------
# No include goes up the pipeline or round in a circle (the linker checks calls: the floors).
add_test(NAME include_graph COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/include_graph.py
         ${CMAKE_SOURCE_DIR})
# The check itself, on small trees: a layered one passes, each kind of arrow back is named.
add_test(NAME include_graph_finds_arrows_back
         COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/tests/scripts/include_graph_test.py
                 ${CMAKE_SOURCE_DIR})

# ---- scenario/ -------------------------------------------------------------------------------
# One executable, a file per idea; scenario/scenario_fixtures.hpp is what they share.
iceplan_add_gtest(scenario_test scenario/load_test.cpp scenario/bad_files_test.cpp
                  scenario/bad_values_test.cpp scenario/solver_settings_test.cpp
                  scenario/overrides_test.cpp scenario/weights_by_kind_test.cpp
                  scenario/zones_test.cpp)
iceplan_add_gtest(geo_positions_test scenario/geo_positions_test.cpp)
add_dependencies(geo_positions_test iceplan)
iceplan_add_gtest(scenario_validate_test scenario/ranges_test.cpp scenario/check_refuses_test.cpp)
iceplan_add_gtest(mesh_test scenario/mesh_test.cpp)
# Several UAVs (uavs:): the loader and validate() of a team.
iceplan_add_gtest(team_loader_test scenario/team_loader_test.cpp)
add_dependencies(scenario_validate_test iceplan)
# Every scenario shipped under scenarios/ passes `iceplan check`.
add_test(NAME scenarios_pass_check
         COMMAND ${CMAKE_SOURCE_DIR}/tests/scenario/check_scenarios.sh $<TARGET_FILE:iceplan>
                 ${CMAKE_SOURCE_DIR})

# ---- geo/ ------------------------------------------------------------------------------------
iceplan_add_gtest(geo_local_frame_test geo/local_frame_test.cpp)

# ---- model/ ----------------------------------------------------------------------------------
iceplan_add_gtest(simulate_test model/simulate_test.cpp)
iceplan_add_gtest(report_test model/report_test.cpp)

# ---- route/ ----------------------------------------------------------------------------------
# Dubins legs, the orienteering tour, the start that flies it, one field row end to end.
iceplan_add_gtest(dubins_test route/dubins_test.cpp)
iceplan_add_gtest(tour_test route/tour_test.cpp)
iceplan_add_gtest(route_start_test route/route_start_test.cpp)
iceplan_add_gtest(field_row_test route/field_row_test.cpp)

# ---- kkt/ ------------------------------------------------------------------------------------
iceplan_add_gtest(block_tridiagonal_ldlt_test kkt/block_tridiagonal_ldlt_test.cpp)
iceplan_add_gtest(kkt_solver_test kkt/kkt_solver_test.cpp)
iceplan_add_gtest(stage_sizes_test kkt/stage_sizes_test.cpp)
iceplan_add_gtest(small_kernels_test kkt/small_kernels_test.cpp)
iceplan_add_gtest(rook_ldlt_test kkt/rook_ldlt_test.cpp)

# ---- nlp/ ------------------------------------------------------------------------------------
# The committed kernels are what codegen/model.py generates today.
add_test(NAME codegen_up_to_date
         COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/codegen/generate.py --check
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
iceplan_add_gtest(kernel_test nlp/kernel_test.cpp)
iceplan_add_gtest(oracle_test nlp/oracle_test.cpp)
iceplan_add_gtest(layout_test nlp/layout_test.cpp)
iceplan_add_gtest(sparsity_test nlp/sparsity_test.cpp)
iceplan_add_gtest(nlp_test nlp/nlp_test.cpp)
iceplan_add_gtest(derivative_checker_test nlp/derivative_checker_test.cpp)
iceplan_add_gtest(initial_guess_test nlp/initial_guess_test.cpp)
iceplan_add_gtest(scaling_test nlp/scaling_test.cpp)
iceplan_add_gtest(bank_floor_test nlp/bank_floor_test.cpp)
iceplan_add_gtest(observe_routed_test nlp/observe_routed_test.cpp)
iceplan_add_gtest(team_test model/team_test.cpp)
iceplan_add_gtest(team_solve_test nlp/team_solve_test.cpp)
iceplan_add_gtest(team_routes_test route/team_routes_test.cpp)
iceplan_add_gtest(coarse_to_fine_test nlp/coarse_to_fine_test.cpp)
iceplan_add_gtest(mesh_refinement_test nlp/mesh_refinement_test.cpp)
iceplan_add_gtest(target_windows_test nlp/target_windows_test.cpp)
iceplan_add_gtest(zones_test nlp/zones_test.cpp)
iceplan_add_gtest(solve_test nlp/solve_test.cpp)
iceplan_add_gtest(shifted_start_test nlp/shifted_start_test.cpp)

# ---- output/ ---------------------------------------------------------------------------------
iceplan_add_gtest(csv_test output/csv_test.cpp)
iceplan_add_gtest(summary_json_test output/summary_json_test.cpp)
target_link_libraries(summary_json_test PRIVATE nlohmann_json::nlohmann_json)
iceplan_add_gtest(safe_write_test output/safe_write_test.cpp)
add_dependencies(safe_write_test iceplan)

# ---- batch/ ----------------------------------------------------------------------------------
iceplan_add_gtest(process_pool_test batch/process_pool_test.cpp)
# One executable, a file per idea; batch/batch_fixtures.hpp is what they share.
iceplan_add_gtest(batch_test batch/sweep_test.cpp batch/summary_test.cpp batch/shards_test.cpp
                  batch/run_outcomes_test.cpp batch/output_dir_test.cpp
                  batch/batch_command_test.cpp batch/stop_test.cpp)
target_link_libraries(batch_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(batch_test iceplan)
iceplan_add_gtest(multi_start_test batch/multi_start_test.cpp)

# ---- mpc/ ------------------------------------------------------------------------------------
iceplan_add_gtest(mpc_parts_test mpc/mpc_parts_test.cpp)
# One executable, a file per idea; mpc/mpc_fixtures.hpp is what they share.
iceplan_add_gtest(mpc_test mpc/flight_test.cpp mpc/fallbacks_test.cpp mpc/plans_test.cpp
                  mpc/mpc_output_test.cpp mpc/mpc_cli_test.cpp)
iceplan_add_gtest(mpc_reroute_test mpc/reroute_test.cpp)
iceplan_add_gtest(mpc_team_test mpc/team_mpc_test.cpp)
target_link_libraries(mpc_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(mpc_test iceplan)
iceplan_add_gtest(mpc_fault_campaign_test mpc/fault_campaign_test.cpp)
target_link_libraries(mpc_fault_campaign_test PRIVATE nlohmann_json::nlohmann_json)

# ---- export/ ---------------------------------------------------------------------------------
# One executable, a file per idea; export/plan_fixtures.hpp is what they share.
iceplan_add_gtest(export_test export/geo_reference_test.cpp export/plan_directory_test.cpp
                  export/thinning_test.cpp export/formats_test.cpp export/export_cli_test.cpp)
target_link_libraries(export_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(export_test iceplan)
iceplan_add_gtest(export_mission_test export/mission_options_test.cpp export/zones_test.cpp)
target_link_libraries(export_mission_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(export_mission_test iceplan)
# docs/outputs.md's ogr2ogr commands (GeoJSON/KML to GPX and Shapefile), run as written; skipped
# where GDAL's tools are not installed (Debian's gdal-bin is not one of scripts/setup.sh's).
add_test(NAME export_ogr2ogr_conversions
         COMMAND ${CMAKE_SOURCE_DIR}/tests/export/ogr2ogr_conversions.sh $<TARGET_FILE:iceplan>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(export_ogr2ogr_conversions PROPERTIES SKIP_RETURN_CODE 77
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")

# ---- cli/ ------------------------------------------------------------------------------------
iceplan_add_gtest(cli_test cli/cli_test.cpp)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test iceplan)
iceplan_add_gtest(team_cli_test cli/team_cli_test.cpp)
target_link_libraries(team_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(team_cli_test iceplan)
iceplan_add_gtest(hostile_input_test cli/hostile_input_test.cpp)
add_dependencies(hostile_input_test iceplan)

# ---- figures/ (scripts/figures.py on real outputs) and the summary.json keys scripts read ------
# The figure script on a really solved scenario (fixture) and on broken directories.
add_test(NAME solve_b09_for_figures
         COMMAND $<TARGET_FILE:iceplan> solve ${CMAKE_SOURCE_DIR}/scenarios/thesis/b09_uncertainty_1target.yaml
                 --quiet --out ${CMAKE_BINARY_DIR}/test-out/b09)
set_tests_properties(solve_b09_for_figures PROPERTIES FIXTURES_SETUP solved_b09)
add_test(NAME figures_from_solved_output
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures/test_figures.sh ${CMAKE_BINARY_DIR}/test-out/b09)
set_tests_properties(figures_from_solved_output PROPERTIES FIXTURES_REQUIRED solved_b09
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")
# The same on a plan with zones, a vessel and a recovery (drawn on the path kinds).
add_test(NAME solve_zones_small_for_figures
         COMMAND $<TARGET_FILE:iceplan> solve ${CMAKE_SOURCE_DIR}/tests/figures/zones_small.yaml
                 --quiet --out ${CMAKE_BINARY_DIR}/test-out/zones_small)
set_tests_properties(solve_zones_small_for_figures PROPERTIES FIXTURES_SETUP solved_zones_small)
add_test(NAME figures_from_zones_plan
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures/test_figures.sh
                 ${CMAKE_BINARY_DIR}/test-out/zones_small)
set_tests_properties(figures_from_zones_plan PROPERTIES FIXTURES_REQUIRED solved_zones_small
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")
# The online-planning kinds on a small flown scenario (fixture, with the cold twin of each step).
add_test(NAME fly_mpc_small_for_figures
         COMMAND $<TARGET_FILE:iceplan> mpc ${CMAKE_SOURCE_DIR}/tests/figures/mpc_small.yaml
                 --compare-cold --quiet --out ${CMAKE_BINARY_DIR}/test-out/mpc_small)
set_tests_properties(fly_mpc_small_for_figures PROPERTIES FIXTURES_SETUP flown_mpc_small)
add_test(NAME figures_from_mpc_output
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures/test_figures_mpc.sh ${CMAKE_BINARY_DIR}/test-out/mpc_small)
set_tests_properties(figures_from_mpc_output PROPERTIES FIXTURES_REQUIRED flown_mpc_small
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")
# The team kinds on a small two-UAV plan (fixture: team_summary.json and one file set per UAV).
add_test(NAME solve_team_small_for_figures
         COMMAND $<TARGET_FILE:iceplan> solve ${CMAKE_SOURCE_DIR}/tests/figures/team_small.yaml
                 --quiet --out ${CMAKE_BINARY_DIR}/test-out/team_small)
set_tests_properties(solve_team_small_for_figures PROPERTIES FIXTURES_SETUP solved_team_small)
add_test(NAME figures_from_team_plan
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures/test_figures_team.sh
                 ${CMAKE_BINARY_DIR}/test-out/team_small)
set_tests_properties(figures_from_team_plan PROPERTIES FIXTURES_REQUIRED solved_team_small
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")
# The team flight kinds on a short two-UAV flight (fixture: team_summary.json with "command":
# "mpc" and one online file set per UAV).
add_test(NAME fly_team_mpc_for_figures
         COMMAND $<TARGET_FILE:iceplan> mpc ${CMAKE_SOURCE_DIR}/tests/data/mpc/two_uavs.yaml
                 --quiet --out ${CMAKE_BINARY_DIR}/test-out/team_mpc)
set_tests_properties(fly_team_mpc_for_figures PROPERTIES FIXTURES_SETUP flown_team_mpc)
add_test(NAME figures_from_team_flight
         COMMAND ${CMAKE_SOURCE_DIR}/tests/figures/test_figures_team_mpc.sh
                 ${CMAKE_BINARY_DIR}/test-out/team_mpc)
set_tests_properties(figures_from_team_flight PROPERTIES FIXTURES_REQUIRED flown_team_mpc
                     ENVIRONMENT "ICEPLAN_PYTHON=${ICEPLAN_PYTHON}")
# The summary.json keys the scripts read (scripts/summary_keys.py) are ones iceplan writes.
add_test(NAME summary_keys_are_written
         COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/tests/output/check_summary_keys.py
                 ${CMAKE_BINARY_DIR}/test-out/b09 ${CMAKE_BINARY_DIR}/test-out/mpc_small
                 ${CMAKE_BINARY_DIR}/test-out/zones_small)
set_tests_properties(summary_keys_are_written PROPERTIES
                     FIXTURES_REQUIRED "solved_b09;flown_mpc_small;solved_zones_small")
