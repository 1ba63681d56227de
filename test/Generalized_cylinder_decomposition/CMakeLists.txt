find_package(GTest REQUIRED)
include(GoogleTest)

# Few executables, each one focused: CGAL translation units compile slowly.
function(gcd_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Generalized_cylinder_decomposition gcd_synthetic_shapes
                                        gcd_default_decomposition gcd_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

gcd_add_test(test_profile_slicer)
gcd_add_test(test_cylindricity_measure)
gcd_add_test(test_synthetic_shapes)
gcd_add_test(test_local_cylinders)
gcd_add_test(test_cover_solvers)
gcd_add_test(test_decomposition)
gcd_add_test(test_segmentation_metrics)
gcd_add_test(test_applications)
if(GCD_SANITIZE)
  # the decomposition runs on three synthetic shapes under the sanitizers, all fifteen
  # otherwise; the skeleton on two junctions, six shapes otherwise
  target_compile_definitions(test_decomposition PRIVATE GCD_REDUCED_SUITE)
  target_compile_definitions(test_applications PRIVATE GCD_REDUCED_SUITE)
endif()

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
