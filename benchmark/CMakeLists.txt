# Google Benchmark micro-benchmarks of the pipeline's stages, each beside a peer where
# CGAL has one, in the same run.
function(gcd_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Generalized_cylinder_decomposition gcd_synthetic_shapes
                                        gcd_default_decomposition gcd_warnings benchmark::benchmark)
endfunction()

gcd_add_benchmark(benchmark_profile_slicer)
# GCC 12 warns of maybe-uninitialized Boost edge descriptors inside CGAL's
# Polygon_mesh_slicer, the peer: not our code.
target_compile_options(benchmark_profile_slicer PRIVATE -Wno-maybe-uninitialized)
gcd_add_benchmark(benchmark_cylindricity)

gcd_add_benchmark(benchmark_local_cylinders)
target_compile_definitions(benchmark_local_cylinders PRIVATE
                           GCD_DEFAULT_PSB_ROOT="${PROJECT_SOURCE_DIR}/../shared/data/psb")

gcd_add_benchmark(benchmark_decomposition_stages)
target_compile_definitions(benchmark_decomposition_stages PRIVATE
                           GCD_DEFAULT_PSB_ROOT="${PROJECT_SOURCE_DIR}/../shared/data/psb")
target_compile_options(benchmark_decomposition_stages PRIVATE -Wno-maybe-uninitialized)

# The paper's applications (skeleton, approximation) beside CGAL's MCF skeleton and VSA.
gcd_add_benchmark(benchmark_applications)
target_compile_definitions(benchmark_applications PRIVATE
                           GCD_DEFAULT_PSB_ROOT="${PROJECT_SOURCE_DIR}/../shared/data/psb")
target_compile_options(benchmark_applications PRIVATE -Wno-maybe-uninitialized)

# The applications on one mesh beside their peers, one CSV line (scripts/applications_suite.sh).
add_executable(applications_suite applications_suite.cpp)
target_link_libraries(applications_suite PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                      gcd_warnings)
target_compile_options(applications_suite PRIVATE -Wno-maybe-uninitialized)

# The data-set runner (not a Google Benchmark): every model, every method, in child processes.
add_executable(psb_benchmark psb_benchmark.cpp)
target_link_libraries(psb_benchmark PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                      gcd_warnings)
target_compile_options(psb_benchmark PRIVATE -Wno-maybe-uninitialized)

# Cost against size: PSB models refined by Loop subdivision, beside SDF (#16).
add_executable(scaling_benchmark scaling_benchmark.cpp)
target_link_libraries(scaling_benchmark PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                      gcd_warnings)
target_compile_options(scaling_benchmark PRIVATE -Wno-maybe-uninitialized)

# How soon a run stops when its callback returns false, stage by stage, on one mesh.
add_executable(cancel_latency cancel_latency.cpp)
target_link_libraries(cancel_latency PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                      gcd_warnings)

# The synthetic tables of benchmark/README.md: both catalogues against their ground truth.
add_executable(synthetic_tables synthetic_tables.cpp)
target_link_libraries(synthetic_tables PRIVATE CGAL::Generalized_cylinder_decomposition gcd_synthetic_shapes
                      gcd_default_decomposition gcd_warnings)

# The labels of meshes on a given number of threads (scripts/check_determinism.sh).
add_executable(determinism_check determinism_check.cpp)
target_link_libraries(determinism_check PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition
                      gcd_warnings)
