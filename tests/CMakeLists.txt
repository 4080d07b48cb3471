# Every tests/test_*.cpp is one QTest executable registered with CTest, run headless.
find_package(mujoco REQUIRED)
find_package(benchmark REQUIRED)

file(GLOB POSTURELAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${POSTURELAB_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE posturelab_engine posturelab_cli_lib Qt6::Test
                        mujoco::mujoco posturelab_warnings)
  if(name MATCHES "^test_gui_")
    target_link_libraries(${name} PRIVATE posturelab_gui_lib)
  endif()
  target_compile_definitions(${name} PRIVATE
    POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    POSTURELAB_CLI_PATH="$<TARGET_FILE:posturelab-cli>")
  add_dependencies(${name} posturelab-cli)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endforeach()

if(POSTURELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- Packaging and fuzzing (helper "pkg"): the Debian package test (tests/packaging) and the
# libFuzzer targets built with clang++ (tests/fuzz). Run them with ctest -R 'packag|fuzz'.
add_subdirectory(packaging)
add_subdirectory(fuzz)
