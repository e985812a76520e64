# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# cmake -P script behind the ctest test `consumer_project` (see test/CMakeLists.txt):
#  1. cmake --install the build tree RESECTION_BUILD_DIR into a scratch prefix;
#  2. check that the installed package needs neither Eigen nor OpenGV;
#  3. configure, build and run test/consumer/ against that prefix with find_package.
cmake_minimum_required(VERSION 3.25)

foreach(var RESECTION_BUILD_DIR CONSUMER_SOURCE_DIR CONSUMER_WORK_DIR)
    if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
        message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
    endif()
endforeach()

set(prefix "${CONSUMER_WORK_DIR}/prefix")
set(build "${CONSUMER_WORK_DIR}/build")
file(REMOVE_RECURSE "${CONSUMER_WORK_DIR}")

function(run_step what)
    message(STATUS "consumer_project: ${what}")
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "consumer_project: ${what} failed (${rc}): ${ARGN}")
    endif()
endfunction()

set(config_args "")
if(CONSUMER_CONFIG)
    set(config_args --config "${CONSUMER_CONFIG}")
endif()

run_step("install into ${prefix}"
         "${CMAKE_COMMAND}" --install "${RESECTION_BUILD_DIR}" --prefix "${prefix}" ${config_args})

file(GLOB_RECURSE package_files "${prefix}/*opencv_resection*.cmake")
if(NOT package_files)
    message(FATAL_ERROR "consumer_project: no CMake package file was installed under ${prefix}")
endif()
foreach(f IN LISTS package_files)
    file(READ "${f}" text)
    if(text MATCHES "opengv|Eigen")
        message(FATAL_ERROR "consumer_project: ${f} refers to OpenGV or Eigen; "
                            "the installed library must need neither")
    endif()
endforeach()

set(configure_args
    -S "${CONSUMER_SOURCE_DIR}" -B "${build}"
    "-Dopencv_resection_ROOT=${prefix}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(CONSUMER_GENERATOR)
    list(APPEND configure_args -G "${CONSUMER_GENERATOR}")
endif()
if(CONSUMER_CXX_COMPILER)
    list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}")
endif()
if(CONSUMER_CONFIG)
    list(APPEND configure_args "-DCMAKE_BUILD_TYPE=${CONSUMER_CONFIG}")
endif()
if(CONSUMER_CXX_FLAGS)  # a sanitized library needs a sanitized executable
    list(APPEND configure_args "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
                               "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_CXX_FLAGS}")
endif()
run_step("configure" "${CMAKE_COMMAND}" ${configure_args})

file(STRINGS "${build}/CMakeCache.txt" found_dir REGEX "^opencv_resection_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found_dir "${found_dir}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${found_dir}" real_found_dir)
string(FIND "${real_found_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
    message(FATAL_ERROR "consumer_project: found opencv_resection in ${found_dir}, not under ${prefix}")
endif()

run_step("build" "${CMAKE_COMMAND}" --build "${build}" ${config_args})

set(exe "${build}/resection_consumer")
if(CONSUMER_CONFIG AND EXISTS "${build}/${CONSUMER_CONFIG}/resection_consumer")
    set(exe "${build}/${CONSUMER_CONFIG}/resection_consumer")
endif()
run_step("run ${exe}" "${exe}")
message(STATUS "consumer_project: passed")
