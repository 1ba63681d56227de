# A static library, so that CGAL's corefinement is compiled once for every program that
# needs the shapes.
add_library(gcd_synthetic_shapes STATIC Synthetic_shapes.cpp)
target_include_directories(gcd_synthetic_shapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gcd_synthetic_shapes PUBLIC CGAL::CGAL PRIVATE gcd_warnings)
if(GCD_SANITIZE)
  # The shapes are the tests' input, not the package: built without the sanitizers, which
  # made CGAL's corefinement the slowest object of that build.
  target_compile_options(gcd_synthetic_shapes PRIVATE -fno-sanitize=all)
endif()

# The pipeline and the mesh reading on a Surface_mesh with the default types, compiled once
# for the tests, benchmarks and examples (see Default_decomposition.h and
# Default_mesh_reading.h), in two files that compile in parallel.
add_library(gcd_default_decomposition STATIC Default_decomposition.cpp Default_mesh_reading.cpp)
target_include_directories(gcd_default_decomposition PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gcd_default_decomposition PUBLIC CGAL::Generalized_cylinder_decomposition
                      PRIVATE gcd_warnings)
if(GCD_SANITIZE)
  # CGAL's soup repair, orientation and triangulation took 348 s to compile at -O2 under the
  # sanitizers, the longest file of that build; the tests read small files.
  set_source_files_properties(Default_mesh_reading.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
