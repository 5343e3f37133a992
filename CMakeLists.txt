cmake_minimum_required(VERSION 3.22)
project(rodforge VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The STEP module (a shared object) links rf_common, so static libraries are position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RODFORGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RODFORGE_BUILD_TESTS "Build the test suite" ON)
option(RODFORGE_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
# The sanitizer build in CI (scripts/run-tests.sh) takes the two heaviest units from the Release tree it has
# just built instead of compiling them again with the sanitizers: the CGAL skeleton unit and the OpenCASCADE
# STEP module. They then run unchecked by ASan and UBSan (docs/benchmarks.md, CI time).
set(RODFORGE_REUSE_HEAVY_UNITS_FROM "" CACHE PATH
    "A built Release tree of the same sources whose CGAL skeleton unit and STEP module this build links")
if(RODFORGE_REUSE_HEAVY_UNITS_FROM)
  # Both trees must define NDEBUG alike, or the reused units would see other class layouts (Eigen, CGAL).
  load_cache("${RODFORGE_REUSE_HEAVY_UNITS_FROM}" READ_WITH_PREFIX reused_ CMAKE_BUILD_TYPE RODFORGE_SANITIZE)
  if(NOT reused_CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$" OR reused_RODFORGE_SANITIZE
     OR NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
    message(FATAL_ERROR "RODFORGE_REUSE_HEAVY_UNITS_FROM needs a Release tree without sanitizers (got "
                        "'${reused_CMAKE_BUILD_TYPE}', RODFORGE_SANITIZE=${reused_RODFORGE_SANITIZE}) and a "
                        "Release or RelWithDebInfo build here")
  endif()
endif()

# A unity build compiles each library, and each stage's tests, as a few large units: Eigen's, CGAL's,
# yaml-cpp's and GoogleTest's templates are then instantiated and optimised once per batch of files rather
# than once per file, which is most of a fresh build's time (docs/benchmarks.md, CI time). The scripts that
# build from scratch turn it on; day-to-day work leaves it off, so that a changed file recompiles alone.
option(RODFORGE_UNITY_BUILD "Compile batches of source files as one unit each (for fresh builds)" OFF)
set(CMAKE_UNITY_BUILD ${RODFORGE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# Every dependency is a Debian package found by CMake (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(KLU REQUIRED)
find_package(spectra 1.0 REQUIRED CONFIG)   # solver: sparse eigenvalues of modal analysis (libspectra-dev, header-only)
find_package(muparser REQUIRED)               # tagging: project parameters (libmuparser-dev)
find_package(urdfdom REQUIRED)               # importer: URDF (liburdfdom-dev)
find_package(OpenCASCADE QUIET)              # importer: STEP (libocct-data-exchange-dev); optional
# topology: section slicing and meshing, skeletons, remeshing, AABB queries (libcgal-dev, header-only
# since CGAL 5.0). The skeleton's Laplacian solves need CGAL's Eigen support (CGAL_EIGEN3_ENABLED).
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL's Eigen support (CGAL::Eigen3_support) is required for the skeleton")
endif()

add_subdirectory(common)
add_subdirectory(solver)
add_subdirectory(importer)
add_subdirectory(model)
add_subdirectory(topology)
add_subdirectory(tagging)
add_subdirectory(exporter)
add_subdirectory(study)
add_subdirectory(cli)
add_subdirectory(simulation)
# The Python module, where pybind11 is installed (scripts/setup.sh: pybind11-dev, python3-dev, python3-numpy).
option(RODFORGE_BUILD_PYTHON "Build the Python module (pybind11)" ON)
if(RODFORGE_BUILD_PYTHON)
  # For Debian's interpreter, whose pybind11 and NumPy these are, rather than one found first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: the Python module is not built (apt-get install pybind11-dev)")
  endif()
endif()
option(RODFORGE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(RODFORGE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(RODFORGE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(LAPACK REQUIRED)  # the hand-written band LU is checked against dgbtrf (liblapack-dev)
  add_subdirectory(tests)
endif()
if(RODFORGE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
