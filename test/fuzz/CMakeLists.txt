# The libFuzzer harness, built by clang with ASan and UBSan (scripts/fuzz.sh configures
# it: -DGCD_BUILD_FUZZER=ON with CMAKE_CXX_COMPILER=clang++).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GCD_BUILD_FUZZER needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_read_and_decompose fuzz_read_and_decompose.cpp)
target_link_libraries(fuzz_read_and_decompose PRIVATE CGAL::Generalized_cylinder_decomposition gcd_warnings)
set(GCD_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzz_read_and_decompose PRIVATE ${GCD_FUZZ_FLAGS} -O2 -g)
target_link_options(fuzz_read_and_decompose PRIVATE ${GCD_FUZZ_FLAGS})
