cmake_minimum_required(VERSION 3.16)
project(Generalized_cylinder_decomposition VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(GCD_BUILD_EXAMPLES   "Build the example programs"                  ON)
option(GCD_BUILD_TESTS      "Build the GoogleTest suites"                 ON)
option(GCD_BUILD_BENCHMARKS "Build the Google Benchmark programs"         ON)
option(GCD_SANITIZE         "Build with AddressSanitizer + UBSan"         OFF)
option(GCD_USE_CCACHE       "Use ccache when it is installed"             ON)
option(GCD_BUILD_FUZZER     "Build the libFuzzer harness (clang only)"    OFF)
option(GCD_BUILD_TOOLS      "Build the gcd command-line tool"             ON)
# AUTO: the Python module is built when pybind11 and a Python with numpy are found; ON: it
# must be (an error otherwise); OFF: never.
set(GCD_BUILD_PYTHON AUTO CACHE STRING "Build the Python module cgal_gcd: AUTO, ON or OFF")
set_property(CACHE GCD_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# CGAL is slow without optimization: tests are built optimized too.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's own configuration checks the build type; it must not override ours.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
# -O2 instead of CMake's default -O3 for Release (a flag given on the command line is
# kept): the pipeline runs as fast (19 PSB models: 39.2 s at -O2, 41.5 s at -O3, the same
# labels) and compiles a third faster (decompose_mesh.cpp: 68 s against 101 s).
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of the Release build" FORCE)
endif()

if(GCD_USE_CCACHE)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  endif()
endif()

# ---------------------------------------------------------------------------
# Dependencies (all from Debian's packages: see scripts/install_dependencies.sh)
# ---------------------------------------------------------------------------
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
# GMP and MPFR come with CGAL's own configuration; CGAL::CGAL links them.
if(NOT GMP_FOUND OR NOT MPFR_FOUND)
  message(FATAL_ERROR "CGAL was configured without GMP and MPFR: install libgmp-dev and libmpfr-dev")
endif()
# TBB, when present, runs the stages that are parallel over samples.
find_package(TBB QUIET)
include(CGAL_TBB_support)

# ---------------------------------------------------------------------------
# Compiler flags shared by every target of the project
# ---------------------------------------------------------------------------
add_library(gcd_warnings INTERFACE)
target_compile_options(gcd_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(gcd_warnings INTERFACE -Wshadow=local)
endif()

if(GCD_SANITIZE)
  # -g1: line tables only, enough for the sanitizers' stack traces. Full debug information
  # of CGAL's templates takes longer to compile and link: test_synthetic_shapes.cpp took
  # 51 s and 53 s with -g, 39 s and 42 s with -g1, its object 24 MB against 11 MB.
  # At -O2 (RelWithDebInfo's): -O1 compiled test_decomposition.cpp in 200 s against 300 s,
  # but its tests ran far longer (Approximation.OfAStraightTube...: 234 s against 83 s).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
  # With sanitizers, GCC 12 reports maybe-uninitialized values inside CGAL's own headers
  # (Epic_converter); the sanitizers themselves check what this warning guesses at.
  target_compile_options(gcd_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

# ---------------------------------------------------------------------------
# The package: header-only
# ---------------------------------------------------------------------------
add_library(CGAL_Generalized_cylinder_decomposition INTERFACE)
add_library(CGAL::Generalized_cylinder_decomposition ALIAS CGAL_Generalized_cylinder_decomposition)
target_include_directories(CGAL_Generalized_cylinder_decomposition INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Generalized_cylinder_decomposition INTERFACE CGAL::CGAL Eigen3::Eigen)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_Generalized_cylinder_decomposition INTERFACE CGAL::TBB_support)
endif()

install(DIRECTORY include/CGAL DESTINATION include)

if(GCD_BUILD_TESTS)
  enable_testing()
endif()

# The synthetic shapes with ground truth, shared by tests, benchmarks and examples.
add_subdirectory(synthetic_shapes)

if(GCD_BUILD_EXAMPLES)
  add_subdirectory(examples/Generalized_cylinder_decomposition)
endif()

if(GCD_BUILD_TOOLS)
  add_subdirectory(tools/gcd)
endif()

if(NOT GCD_BUILD_PYTHON STREQUAL "OFF")
  add_subdirectory(tools/python)
endif()

if(GCD_BUILD_TESTS)
  add_subdirectory(test/Generalized_cylinder_decomposition)
endif()

if(GCD_BUILD_FUZZER)
  add_subdirectory(test/fuzz)
endif()

if(GCD_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmark)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

# Documentation: `cmake --build build --target doc` when Doxygen is installed; a Doxygen
# warning fails it (WARN_AS_ERROR in the Doxyfile).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(doc/Generalized_cylinder_decomposition/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                    COMMENT "Generating the package documentation" VERBATIM)
endif()
