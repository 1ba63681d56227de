# Small programs, one idea each. Each one also runs as a ctest test on bundled data.
function(gcd_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                                        gcd_warnings ${ARGN})
  # An example's text is what a user compiles alone, with the package's headers only. Here
  # the build declares the default pipeline and mesh reading compiled elsewhere (extern
  # templates), and gcd_default_decomposition has them compiled once for every example,
  # where each example compiled both itself (decompose_mesh.cpp 122 s, 50 s without them).
  target_compile_options(${name} PRIVATE
                         "SHELL:-include ${PROJECT_SOURCE_DIR}/synthetic_shapes/Default_mesh_reading.h")
endfunction()

gcd_add_example(measure_cylindricity)
target_compile_definitions(measure_cylindricity PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gcd_add_example(slice_mesh)
gcd_add_example(write_synthetic_shapes gcd_synthetic_shapes)
gcd_add_example(decompose_mesh)
target_compile_definitions(decompose_mesh PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gcd_add_example(overlapping_cover)
target_compile_definitions(overlapping_cover PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gcd_add_example(custom_measure_and_solver)
target_compile_definitions(custom_measure_and_solver PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gcd_add_example(extract_skeleton)
target_compile_definitions(extract_skeleton PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gcd_add_example(approximate_shape)
target_compile_definitions(approximate_shape PRIVATE GCD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

set(GCD_DATA ${PROJECT_SOURCE_DIR}/data)
if(GCD_BUILD_TESTS)
  add_test(NAME example_measure_cylindricity
           COMMAND measure_cylindricity ${GCD_DATA}/elbow.off ${GCD_DATA}/elbow_axis.polylines.txt
                   ${CMAKE_CURRENT_BINARY_DIR}/elbow_control_profiles.polylines.txt)
  set_tests_properties(example_measure_cylindricity PROPERTIES PASS_REGULAR_EXPRESSION "cylindricity = ")
  add_test(NAME example_slice_mesh COMMAND slice_mesh ${GCD_DATA}/elbow.off 0.2 0 0.3 1 0 0.2)
  set_tests_properties(example_slice_mesh PROPERTIES PASS_REGULAR_EXPRESSION "1 profile")
  add_test(NAME example_write_synthetic_shapes
           COMMAND write_synthetic_shapes ${CMAKE_CURRENT_BINARY_DIR}/synthetic_shapes)
  # the shapes' files are the input of gcd's viewer test (tools/gcd/CMakeLists.txt)
  set_tests_properties(example_write_synthetic_shapes PROPERTIES PASS_REGULAR_EXPRESSION "table.off"
                                                                 FIXTURES_SETUP synthetic_shape_files)
  add_test(NAME example_decompose_mesh COMMAND decompose_mesh ${GCD_DATA}/t_junction.off
                                               ${CMAKE_CURRENT_BINARY_DIR}/t_junction_parts)
  set_tests_properties(example_decompose_mesh PROPERTIES PASS_REGULAR_EXPRESSION "2 parts")
  add_test(NAME example_overlapping_cover COMMAND overlapping_cover ${GCD_DATA}/t_junction.off)
  set_tests_properties(example_overlapping_cover PROPERTIES PASS_REGULAR_EXPRESSION "overlapping cover: ")
  add_test(NAME example_custom_measure_and_solver COMMAND custom_measure_and_solver ${GCD_DATA}/t_junction.off)
  set_tests_properties(example_custom_measure_and_solver PROPERTIES PASS_REGULAR_EXPRESSION "cheapest covers")
  add_test(NAME example_extract_skeleton COMMAND extract_skeleton ${GCD_DATA}/t_junction.off
                                                 ${CMAKE_CURRENT_BINARY_DIR}/t_junction_skeleton.polylines.txt)
  set_tests_properties(example_extract_skeleton PROPERTIES PASS_REGULAR_EXPRESSION "branches: 3, junctions: 1")
  add_test(NAME example_approximate_shape COMMAND approximate_shape ${GCD_DATA}/t_junction.off
                                                  ${CMAKE_CURRENT_BINARY_DIR}/t_junction_approximation.off 10 200)
  set_tests_properties(example_approximate_shape PROPERTIES PASS_REGULAR_EXPRESSION "M21 ")
endif()
