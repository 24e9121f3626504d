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

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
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

set(ICEPLAN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ICEPLAN_WERROR)
  list(APPEND ICEPLAN_WARNINGS -Werror)
endif()

add_library(iceplan_core STATIC
  src/errors.cpp
  src/scenario.cpp
  src/layout.cpp
  src/dynamics.cpp
  src/collocation_nlp.cpp
  src/kernel_params.cpp
  src/initial_guess.cpp
  src/report.cpp
  src/sparsity.cpp
  src/solve.cpp
  src/simulate.cpp
  src/writers.cpp
  src/batch.cpp
  src/process_pool.cpp
  src/geo.cpp
  src/thinning.cpp
  src/plan_directory.cpp
  src/export.cpp
  src/mpc.cpp
  src/mpc_writers.cpp
  src/warm_start.cpp
  src/heap.cpp
  src/summary_json.cpp
)
target_include_directories(iceplan_core PUBLIC include PRIVATE src)
target_compile_options(iceplan_core PRIVATE ${ICEPLAN_WARNINGS})
target_compile_definitions(iceplan_core PUBLIC ICEPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(iceplan_core
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT PkgConfig::GEOGRAPHICLIB yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
          Threads::Threads)

add_executable(iceplan
  src/cli/main.cpp
  src/cli/scenario_args.cpp
  src/cli/solve_command.cpp
  src/cli/batch_command.cpp
  src/cli/export_command.cpp
  src/cli/mpc_command.cpp
)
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
target_link_libraries(bench_mpc_warm_start PRIVATE iceplan_core fmt::fmt)
set_target_properties(bench_mpc_warm_start PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Regenerate the kernels from the SymPy model: `cmake --build build --target codegen`.
add_custom_target(codegen
  COMMAND ${ICEPLAN_PYTHON} ${CMAKE_SOURCE_DIR}/codegen/generate.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating src/generated/ from codegen/model.py")

if(ICEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
