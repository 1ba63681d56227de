# cgal_gcd, the Python module (pybind11 and numpy, Debian's pybind11-dev and python3-numpy),
# built on the pipeline compiled once in gcd_default_decomposition. The package folder
# ${PROJECT_BINARY_DIR}/python/cgal_gcd holds the compiled _core and the Python sources, so
# that PYTHONPATH=${PROJECT_BINARY_DIR}/python imports it from the build tree.

# The interpreter the module is for: the first of `python3` on the PATH and Debian's
# /usr/bin/python3 that has numpy (an interpreter earlier on the PATH, pyenv's say, may
# have none). -DPython_EXECUTABLE=... chooses another.
if(NOT Python_EXECUTABLE)
  foreach(candidate IN ITEMS python3 /usr/bin/python3)
    unset(gcd_python_candidate CACHE)
    find_program(gcd_python_candidate NAMES ${candidate})
    if(gcd_python_candidate)
      execute_process(COMMAND ${gcd_python_candidate} -c "import numpy" RESULT_VARIABLE no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python_EXECUTABLE ${gcd_python_candidate} CACHE FILEPATH "The Python the module is built for")
        break()
      endif()
    endif()
  endforeach()
  unset(gcd_python_candidate CACHE)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  set(reason "Python ${Python_VERSION} with its headers: ${Python_FOUND}; pybind11: ${pybind11_FOUND}")
  if(GCD_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "GCD_BUILD_PYTHON=ON, but the Python module cannot be built (${reason}): "
                        "scripts/install_dependencies.sh --python installs what it needs")
  endif()
  message(STATUS "The Python module is not built (${reason})")
  return()
endif()
message(STATUS "The Python module is built for ${Python_EXECUTABLE} (Python ${Python_VERSION})")

# a shared module links the pipeline's static library
set_property(TARGET gcd_default_decomposition PROPERTY POSITION_INDEPENDENT_CODE ON)

set(package_dir ${PROJECT_BINARY_DIR}/python/cgal_gcd)
pybind11_add_module(_core MODULE
  src/Module.cpp
  src/Mesh_arrays.cpp
  src/Run_control.cpp
  src/Decomposition_binding.cpp
  src/Application_bindings.cpp
  src/Metrics_binding.cpp)
target_include_directories(_core PRIVATE ${PROJECT_SOURCE_DIR}/benchmark)
target_link_libraries(_core PRIVATE CGAL::Generalized_cylinder_decomposition gcd_default_decomposition gcd_warnings)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

set(python_sources __init__.py batch.py)
foreach(source IN LISTS python_sources)
  configure_file(cgal_gcd/${source} ${package_dir}/${source} COPYONLY)
endforeach()

# Where `cmake --install` puts the package, under the prefix: the interpreter's own scheme
# (on Debian lib/python3.X/dist-packages, which /usr/local/lib/... is on sys.path for).
if(NOT GCD_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
            "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '@', 'base': '@'}); print(p[2:].removeprefix('local/'))"
    OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GCD_PYTHON_INSTALL_DIR ${platlib} CACHE PATH "Where cmake --install puts cgal_gcd, under the prefix")
endif()
install(TARGETS _core LIBRARY DESTINATION ${GCD_PYTHON_INSTALL_DIR}/cgal_gcd)
list(TRANSFORM python_sources PREPEND cgal_gcd/)
install(FILES ${python_sources} DESTINATION ${GCD_PYTHON_INSTALL_DIR}/cgal_gcd)

# pytest (Debian's python3-pytest), a ctest case per file so that ctest runs them side by side
if(GCD_BUILD_TESTS)
  set(environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "GCD_DATA_DIR=${PROJECT_SOURCE_DIR}/data"
                  "GCD_PSB_DIR=${PROJECT_SOURCE_DIR}/../shared/data/psb")
  if(TARGET gcd)
    list(APPEND environment "GCD_TOOL=$<TARGET_FILE:gcd>")
  endif()
  foreach(suite decompose applications interrupt batch)
    add_test(NAME python_${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/test/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 600)
  endforeach()
endif()
