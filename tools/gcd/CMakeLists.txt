# gcd, the command-line tool: CLI11 for the command line, nlohmann-json for the JSON
# outputs and tinygltf for the glTF ones (Debian's libcli11-dev, nlohmann-json3-dev and
# libtinygltf-dev). Built on the pipeline compiled once in gcd_default_decomposition.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(TinyGLTF REQUIRED)

add_executable(gcd
  main.cpp
  Progress_bar.cpp
  Atomic_file.cpp
  Decomposition_options.cpp
  Decomposition_run.cpp
  Decomposition_files.cpp
  Gltf_output.cpp
  Decompose_command.cpp
  Application_commands.cpp
  Measure_command.cpp
  Batch_command.cpp
  View_command.cpp)
target_link_libraries(gcd PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                                  CLI11::CLI11 nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF gcd_warnings)
target_compile_definitions(gcd PRIVATE GCD_SOURCE_VIEWER_DIR="${PROJECT_SOURCE_DIR}/tools/viewer/dist")
install(TARGETS gcd RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/viewer/dist/ DESTINATION share/gcd/viewer OPTIONAL)

# The tool's tests: each subcommand on bundled meshes, the outputs against the JSON Schema
# and the Khronos glTF validator, and the viewer in headless Chromium. The last two need
# the viewer's npm packages (scripts/install_viewer.sh, which scripts/test.sh runs).
if(GCD_BUILD_TESTS)
  set(gcd_test_script ${CMAKE_CURRENT_SOURCE_DIR}/test/test_gcd.sh)
  foreach(case decompose outputs json exit_codes interrupt progress skeleton approximate measure batch
               batch_killed batch_interrupted viewer)
    set(arguments $<TARGET_FILE:gcd> ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tools/viewer
                  ${CMAKE_CURRENT_BINARY_DIR}/test_${case} ${case})
    if(case STREQUAL "viewer")
      # three parts, each in sight from the viewer's first camera
      if(TARGET write_synthetic_shapes)
        list(APPEND arguments
             ${PROJECT_BINARY_DIR}/examples/Generalized_cylinder_decomposition/synthetic_shapes/x_junction.off)
      else()
        list(APPEND arguments ${PROJECT_SOURCE_DIR}/data/t_junction.off)
      endif()
    endif()
    add_test(NAME gcd_${case} COMMAND bash ${gcd_test_script} ${arguments})
    set_tests_properties(gcd_${case} PROPERTIES TIMEOUT 300)
  endforeach()
  if(TARGET write_synthetic_shapes)
    # example_write_synthetic_shapes writes the file (examples/.../CMakeLists.txt)
    set_tests_properties(gcd_viewer PROPERTIES FIXTURES_REQUIRED synthetic_shape_files)
  endif()
endif()
