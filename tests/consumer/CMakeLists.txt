# SPDX-License-Identifier: GPL-3.0-or-later
# An outside project using the installed engine: find_package(PostureLab) and
# posturelab::engine, nothing else from this source tree. Built and run by the ctest test
# engine_package_consumer (run_consumer_test.cmake) against `cmake --install` output.
cmake_minimum_required(VERSION 3.25)
project(PostureLabConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(PostureLab 0.1 REQUIRED)
add_executable(posturelab_consumer main.cpp)
target_link_libraries(posturelab_consumer PRIVATE posturelab::engine)
