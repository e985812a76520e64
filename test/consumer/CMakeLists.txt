# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# A downstream project: uses the installed resection module through its CMake package only.
cmake_minimum_required(VERSION 3.25)
project(resection_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(opencv_resection 0.1 REQUIRED)
message(STATUS "opencv_resection ${opencv_resection_VERSION} from ${opencv_resection_DIR}")

add_executable(resection_consumer main.cpp)
target_link_libraries(resection_consumer PRIVATE opencv_resection::opencv_resection)
