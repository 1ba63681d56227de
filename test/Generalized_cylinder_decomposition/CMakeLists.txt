find_package(GTest REQUIRED)
include(GoogleTest)

# Few executables, each one focused: CGAL translation units compile slowly.
function(gcd_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Generalized_cylinder_decomposition gcd_synthetic_shapes
                                        gcd_default_decomposition gcd_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

# In the order of their compile times, longest first (sanitizer build: test_decomposition
# 248 s, test_applications 242 s, test_local_cylinders 146 s, test_unusual_input 133 s,
# test_profile_slicer 100 s, ...): Ninja starts them in this order, so that no long one is
# left alone at the end.
gcd_add_test(test_decomposition)
gcd_add_test(test_applications)
gcd_add_test(test_local_cylinders)

# The manual's table of unusual input: the reader and repair, the decomposition, and the
# exit code of the decompose_mesh example, when it is built.
gcd_add_test(test_unusual_input)
if(GCD_SANITIZE)
  # a tenth of the million faces and of the hundred thousand components
  target_compile_definitions(test_unusual_input PRIVATE GCD_REDUCED_SUITE)
endif()
target_compile_definitions(test_unusual_input PRIVATE
                           GCD_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/test/fuzz/regressions")
if(TARGET decompose_mesh)
  target_compile_definitions(test_unusual_input PRIVATE GCD_DECOMPOSE_MESH="$<TARGET_FILE:decompose_mesh>")
  add_dependencies(test_unusual_input decompose_mesh)
endif()

gcd_add_test(test_profile_slicer)
gcd_add_test(test_cylindricity_measure)
gcd_add_test(test_synthetic_shapes)
gcd_add_test(test_cover_solvers)
gcd_add_test(test_segmentation_metrics)
if(GCD_SANITIZE)
  # the decomposition runs on three synthetic shapes under the sanitizers, all fifteen
  # otherwise; the skeleton on two junctions, six shapes otherwise
  target_compile_definitions(test_decomposition PRIVATE GCD_REDUCED_SUITE)
  target_compile_definitions(test_applications PRIVATE GCD_REDUCED_SUITE)
  # -O1, the sanitizers' own advice, for the test programs whose run time is mostly in
  # gcd_default_decomposition, which stays at -O2: a third less compile time
  # (test_decomposition.cpp 200 s against 300 s, compiled one after the other).
  # test_applications and test_local_cylinders keep -O2: the approximation with its
  # Hausdorff distances, and the local cylinders, run in them
  # (Approximation.OfAStraightTube... took 234 s against 83 s at -O1).
  foreach(program test_unusual_input test_decomposition test_profile_slicer test_cylindricity_measure
                  test_synthetic_shapes test_cover_solvers test_segmentation_metrics)
    target_compile_options(${program} PRIVATE -O1)
  endforeach()
endif()

# The benchmark's report generator on a run made by hand (benchmark/report; Debian's
# Python with python3-matplotlib, which scripts/install_dependencies.sh --report installs).
if(NOT GCD_SANITIZE)
  add_test(NAME report_generator
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/benchmark/report/test_make_report.py)
endif()
