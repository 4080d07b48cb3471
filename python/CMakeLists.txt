# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package `posturelab` for Debian's python3, built into build/python/posturelab/:
#   PYTHONPATH=build/python /usr/bin/python3 -c "import posturelab"
# the compiled engine `posturelab._posturelab` (pybind11) and the Python beside it (posturelab/:
# executors, pandas, plots, its PEP 561 stubs and py.typed). The package python3-posturelab
# (component python, cmake/Packaging.cmake) installs it into /usr/lib/python3/dist-packages/posturelab. Debian's interpreter is used
# even when another python3 comes first on PATH (a pyenv one may lack NumPy): pass
# -DPython3_EXECUTABLE=... to build for another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

pybind11_add_module(posturelab_python MODULE NO_EXTRAS
  module.cpp scene_bindings.cpp simulation_bindings.cpp kinematics_bindings.cpp
  planning_bindings.cpp sweep_bindings.cpp)
set_target_properties(posturelab_python PROPERTIES
  OUTPUT_NAME _posturelab AUTOMOC OFF
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/posturelab)
target_include_directories(posturelab_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(posturelab_python PRIVATE POSTURELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(posturelab_python PRIVATE posturelab_engine posturelab_warnings)

# The package's Python files, copied beside the extension (configure_file re-runs cmake when
# one of them changes).
set(POSTURELAB_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(_file IN LISTS POSTURELAB_PYTHON_FILES)
  configure_file(posturelab/${_file} ${PROJECT_BINARY_DIR}/python/posturelab/${_file} COPYONLY)
endforeach()
list(TRANSFORM POSTURELAB_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/posturelab/)

install(TARGETS posturelab_python LIBRARY DESTINATION lib/python3/dist-packages/posturelab COMPONENT python)
install(FILES ${POSTURELAB_PYTHON_FILES} DESTINATION lib/python3/dist-packages/posturelab COMPONENT python)

if(POSTURELAB_BUILD_TESTS AND POSTURELAB_SANITIZE_THREAD)
  # The module's released GIL under ThreadSanitizer: test_threads.py (every controller and a
  # two-worker sweep in Python threads at once on one scene) in Debian's python3 with the TSan
  # runtime preloaded, the module instrumented, Python and NumPy not (CPython's GIL is a pthread
  # mutex and condition variable, which TSan's interceptors see). Only Debian's interpreter
  # binary: a pyenv shim is a bash script, and bash ends in a segmentation fault at start with
  # libtsan preloaded (docs/reliability.md).
  add_dependencies(posturelab_threaded_tests posturelab_python)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                  OUTPUT_VARIABLE _tsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  add_test(NAME test_python_threads_tsan
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_threads.py)
  set_tests_properties(test_python_threads_tsan PROPERTIES LABELS threads TIMEOUT 600 ENVIRONMENT
    "LD_PRELOAD=${_tsan_runtime};TSAN_OPTIONS=halt_on_error=1:ignore_noninstrumented_modules=1:suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp;PYTHONPATH=${PROJECT_BINARY_DIR}/python;POSTURELAB_SCENES_DIR=${PROJECT_SOURCE_DIR}/scenes;PYTHONDONTWRITEBYTECODE=1")
elseif(POSTURELAB_BUILD_TESTS)
  # pytest on python/tests with the module from the build tree, Debian's NumPy and pytest.
  add_test(NAME test_python
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # A run with skips and no failure or error ("30 passed, 2 skipped in 4.1s", a line of its
  # own) is reported by ctest as skipped, not passed; -rs names each skip and its reason.
  set_tests_properties(test_python PROPERTIES TIMEOUT 600 COST 8
    SKIP_REGULAR_EXPRESSION "(^|\n)([0-9]+ passed, )?[0-9]+ skipped(, [0-9]+ warnings?)? in "
    ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;POSTURELAB_CLI=$<TARGET_FILE:posturelab-cli>;POSTURELAB_SCENES_DIR=${PROJECT_SOURCE_DIR}/scenes;PYTHONDONTWRITEBYTECODE=1")
  # The package's stubs against its users: Debian's mypy --strict (python3-mypy) on examples/ and
  # on a test that uses every public name (python/mypy.ini says which libraries are taken as Any).
  add_test(NAME test_python_types
           COMMAND ${Python3_EXECUTABLE} -m mypy --config-file ${CMAKE_CURRENT_SOURCE_DIR}/mypy.ini
                   --no-incremental --cache-dir=/dev/null
                   ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_public_names.py)
  set_tests_properties(test_python_types PROPERTIES TIMEOUT 300 COST 10
    ENVIRONMENT "MYPYPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
  # The module's memory safety: the sanitizer build leaves the module out (an instrumented
  # extension needs the sanitizer runtimes preloaded into python3), so the tests of what it
  # hands to Python and takes back (a trace view outliving its run, copied scenes) run under
  # valgrind's memcheck against this build; PYTHONMALLOC=malloc lets memcheck see Python's own
  # allocations. ≈ 15 s of CPU (release build).
  find_program(POSTURELAB_VALGRIND valgrind DOC "valgrind, for the Python module's memory test")
  if(POSTURELAB_VALGRIND)
    add_test(NAME test_python_memory
             COMMAND ${POSTURELAB_VALGRIND} -q --error-exitcode=99 --leak-check=no
                     ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_simulate.py ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_scene.py
                     -k "read_only_view or independent")
    set_tests_properties(test_python_memory PROPERTIES TIMEOUT 900 COST 60 ENVIRONMENT
      "PYTHONMALLOC=malloc;PYTHONPATH=${PROJECT_BINARY_DIR}/python;POSTURELAB_CLI=$<TARGET_FILE:posturelab-cli>;POSTURELAB_SCENES_DIR=${PROJECT_SOURCE_DIR}/scenes;PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()

# The module is built for one interpreter ABI (e.g. cpython-311): the package depends on that
# python3 and on NumPy (the arrays it returns).
math(EXPR _next_minor "${Python3_VERSION_MINOR} + 1")
set(POSTURELAB_PYTHON_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_next_minor}), python3-numpy"
    PARENT_SCOPE)

# The Python row of the around-the-loop benchmark (tests/bench/bench_around_loop.cpp,
# BM_PythonSimulate) starts this interpreter on this module.
if(TARGET posturelab-bench)
  add_dependencies(posturelab-bench posturelab_python)
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/tests/bench/bench_around_loop.cpp
               DIRECTORY ${PROJECT_SOURCE_DIR}/tests/bench APPEND PROPERTY COMPILE_DEFINITIONS
               POSTURELAB_PYTHON_PROGRAM="${Python3_EXECUTABLE}" POSTURELAB_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
endif()
