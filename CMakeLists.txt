cmake_minimum_required(VERSION 3.25)
project(iceplan VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ICEPLAN_BUILD_TESTS "Build the test suite" ON)
option(ICEPLAN_WERROR "Treat warnings as errors" OFF)
option(ICEPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# src/kkt/ plugs into Ipopt through classes whose headers Debian does not ship; the copies in
# third_party/ are 3.11.9's, and must match the library's ABI.
if(NOT IPOPT_VERSION VERSION_EQUAL 3.11.9)
  message(FATAL_ERROR "iceplan needs Ipopt 3.11.9 (Debian's coinor-libipopt-dev), found "
                      "${IPOPT_VERSION}: third_party/ipopt-3.11.9/ holds that release's headers")
endif()
find_package(LAPACK REQUIRED)
# Debian's libgeographiclib-dev ships a pkg-config file; its FindGeographicLib.cmake lives
# outside CMake's module path and defines no target.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Debian's python3 with python3-sympy: the code generator and its up-to-date test need it.
find_program(ICEPLAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ICEPLAN_PYTHON)
  find_program(ICEPLAN_PYTHON NAMES python3 REQUIRED)
endif()

if(ICEPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ICEPLAN_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  # Everything is instrumented for coverage and checked by ASan and UBSan (undefined behaviour
  # stops the run); only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(ICEPLAN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ICEPLAN_WERROR)
  list(APPEND ICEPLAN_WARNINGS -Werror)
endif()

# A stage of the pipeline: one static library per folder of src/ (support: the files at the top
# of src/), linking only the stages it DEPENDS on, which are below it, and the outside libraries
# it calls (LIBRARIES). iceplan_<stage>_floor links every object of the stage with only those,
# so a call to a stage above fails the build; scripts/include_graph.py (ctest include_graph)
# refuses an include upwards that needs no code, reading DEPENDS from here.
function(iceplan_add_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 STAGE "" "" "SOURCES;DEPENDS;LIBRARIES")
  add_library(iceplan_${name} STATIC ${STAGE_SOURCES})
  target_include_directories(iceplan_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(iceplan_${name} PRIVATE ${ICEPLAN_WARNINGS})
  list(TRANSFORM STAGE_DEPENDS PREPEND iceplan_)
  target_link_libraries(iceplan_${name} PUBLIC Eigen3::Eigen ${STAGE_DEPENDS}
                        PRIVATE ${STAGE_LIBRARIES})
  add_executable(iceplan_${name}_floor ${PROJECT_SOURCE_DIR}/cmake/link_floor.cpp)
  target_link_libraries(iceplan_${name}_floor
                        PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,iceplan_${name}>")
  set_target_properties(iceplan_${name}_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR}/floors)
  set_property(GLOBAL APPEND PROPERTY ICEPLAN_STAGES iceplan_${name})
endfunction()

# In pipeline order, each above the ones it depends on.
iceplan_add_stage(support SOURCES src/text.cpp src/input_file.cpp src/errors.cpp)
iceplan_add_stage(geo SOURCES src/geo/local_frame.cpp LIBRARIES PkgConfig::GEOGRAPHICLIB)
iceplan_add_stage(kkt
  SOURCES src/kkt/block_tridiagonal_ldlt.cpp src/kkt/kkt_solver.cpp src/kkt/rook_ldlt.cpp
  LIBRARIES PkgConfig::IPOPT LAPACK::LAPACK)
iceplan_add_stage(scenario
  SOURCES
    src/scenario/yaml_reader.cpp
    src/scenario/position.cpp
    src/scenario/mesh.cpp
    src/scenario/geometry.cpp
    src/scenario/geojson_targets.cpp
    src/scenario/schema.cpp
    src/scenario/validate.cpp
    src/scenario/overrides.cpp
    src/scenario/scenario.cpp
  DEPENDS support geo
  LIBRARIES yaml-cpp nlohmann_json::nlohmann_json)
iceplan_add_stage(model
  SOURCES src/model/dynamics.cpp src/model/simulate.cpp src/model/report.cpp src/model/team.cpp
  DEPENDS scenario)
iceplan_add_stage(route
  SOURCES src/route/dubins.cpp src/route/tour.cpp src/route/route.cpp src/route/guidance.cpp
          src/route/team_routes.cpp
  DEPENDS model)
iceplan_add_stage(nlp
  SOURCES
    src/nlp/layout.cpp
    src/nlp/kernel_params.cpp
    src/nlp/sparsity.cpp
    src/nlp/collocation_nlp.cpp
    src/nlp/initial_guess.cpp
    src/nlp/shifted_start.cpp
    src/nlp/memory_estimate.cpp
    src/nlp/scaling.cpp
    src/nlp/coarse_to_fine.cpp
    src/nlp/plan_interpolation.cpp
    src/nlp/mesh_refinement.cpp
    src/nlp/target_windows.cpp
    src/nlp/solve.cpp
    src/nlp/passes.cpp
  DEPENDS route kkt
  LIBRARIES PkgConfig::IPOPT)
iceplan_add_stage(output
  SOURCES src/output/csv.cpp src/output/staged_file.cpp src/output/writers.cpp
          src/output/summary_json.cpp
  DEPENDS route
  LIBRARIES nlohmann_json::nlohmann_json fmt::fmt)
iceplan_add_stage(batch
  SOURCES
    src/batch/sweep_file.cpp
    src/batch/sweep_runs.cpp
    src/batch/process_pool.cpp
    src/batch/multi_start.cpp
    src/batch/summary_table.cpp
    src/batch/batch.cpp
  DEPENDS nlp output
  LIBRARIES yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
iceplan_add_stage(mpc
  SOURCES src/mpc/mpc.cpp src/mpc/plant.cpp src/mpc/beliefs.cpp src/mpc/failure_policy.cpp
          src/mpc/warm_start.cpp src/mpc/mpc_writers.cpp src/mpc/reroute.cpp
  DEPENDS nlp output
  LIBRARIES nlohmann_json::nlohmann_json fmt::fmt)
iceplan_add_stage(export
  SOURCES
    src/export/geo_reference.cpp
    src/export/thinning.cpp
    src/export/plan_directory.cpp
    src/export/zones.cpp
    src/export/mission_items.cpp
    src/export/export.cpp
    src/export/export_warnings.cpp
    src/export/mission_file.cpp
  DEPENDS output
  LIBRARIES nlohmann_json::nlohmann_json fmt::fmt)
# src/kkt/ and src/nlp/ plug into Ipopt through its internal classes (third_party/).
foreach(stage kkt nlp)
  target_include_directories(iceplan_${stage} SYSTEM PRIVATE third_party/ipopt-3.11.9/include/coin)
endforeach()
target_compile_definitions(iceplan_support PUBLIC ICEPLAN_VERSION="${PROJECT_VERSION}")

# Every stage, for the CLI, the tests and the benchmarks.
add_library(iceplan_core INTERFACE)
get_property(ICEPLAN_STAGES GLOBAL PROPERTY ICEPLAN_STAGES)
target_link_libraries(iceplan_core INTERFACE ${ICEPLAN_STAGES})

# The command line's grammar and commands; main.cpp runs them (the CLI fuzz target parses).
set(ICEPLAN_CLI_SOURCES
  src/cli/app.cpp
  src/cli/scenario_args.cpp
  src/cli/solve_command.cpp
  src/cli/batch_command.cpp
  src/cli/export_command.cpp
  src/cli/mpc_command.cpp)
add_executable(iceplan src/cli/main.cpp ${ICEPLAN_CLI_SOURCES} src/cli/heap.cpp)
target_include_directories(iceplan PRIVATE src)
target_compile_options(iceplan PRIVATE ${ICEPLAN_WARNINGS})
target_link_libraries(iceplan PRIVATE iceplan_core fmt::fmt)
if(TARGET CLI11::CLI11)
  target_link_libraries(iceplan PRIVATE CLI11::CLI11)
endif()
set_target_properties(iceplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Benchmarks that print tables (scripts/bench_*.sh run them); timing never gates a test.
add_executable(bench_mpc_warm_start bench/mpc_warm_start.cpp)
target_compile_options(bench_mpc_warm_start PRIVATE ${ICEPLAN_WARNINGS})
target_sources(bench_mpc_warm_start PRIVATE src/cli/heap.cpp)
target_include_directories(bench_mpc_warm_start PRIVATE src)
target_link_libraries(bench_mpc_warm_start PRIVATE iceplan_core fmt::fmt)
set_target_properties(bench_mpc_warm_start PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(bench_block_tridiagonal_ldlt bench/block_tridiagonal_ldlt.cpp)
target_include_directories(bench_block_tridiagonal_ldlt PRIVATE src)
target_compile_options(bench_block_tridiagonal_ldlt PRIVATE ${ICEPLAN_WARNINGS})
target_link_libraries(bench_block_tridiagonal_ldlt PRIVATE iceplan_core)
set_target_properties(bench_block_tridiagonal_ldlt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Regenerate the kernels from the SymPy model: `cmake --build build --target codegen`.
add_custom_target(codegen
  COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/codegen/generate.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating src/nlp/generated/ from codegen/model.py")

# `cmake --install build --prefix P`: the CLI, the library and its public headers, the figure and
# comparison scripts the README documents, and the example scenarios.
include(GNUInstallDirs)
install(TARGETS iceplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${ICEPLAN_STAGES} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/iceplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(PROGRAMS scripts/figures.py scripts/compare.py scripts/thesis_table.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/iceplan/scripts)
install(FILES scripts/summary_keys.py DESTINATION ${CMAKE_INSTALL_DATADIR}/iceplan/scripts)
install(DIRECTORY scenarios/examples scenarios/thesis scenarios/sweeps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/iceplan/scenarios)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES docs/usage.md docs/solver.md docs/architecture.md docs/outputs.md docs/formulation.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY docs/benchmarks DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# `cd build && cpack -G DEB`: a .deb whose dependencies are the runtime halves of the Debian
# packages scripts/setup.sh installs (dpkg-shlibdeps finds the libraries; Python for scripts).
set(CPACK_PACKAGE_NAME iceplan)
set(CPACK_PACKAGE_CONTACT "iceplan developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "UAV path planner for ice intelligence (collocation NLP, Ipopt)")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy, python3-pandas, python3-matplotlib, python3-yaml")
include(CPack)

if(ICEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ICEPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
