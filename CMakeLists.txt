# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Standalone build of the resection module (cv::resection) against an installed OpenCV.
# Inside an OpenCV source build only modules/resection/ is used (OPENCV_EXTRA_MODULES_PATH).
cmake_minimum_required(VERSION 3.25)
project(resection VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Closed-form photogrammetric orientation for OpenCV")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
    set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RESECTION_BUILD_TESTS "Build the GoogleTest suite (needs GTest, OpenGV)" ON)
option(RESECTION_BUILD_PERF "Build the Google Benchmark programs (needs benchmark; OpenGV optional)" ON)
option(RESECTION_BUILD_SAMPLES "Build the sample programs" ON)
option(RESECTION_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RESECTION_WARNINGS_AS_ERRORS "Turn compiler warnings in this project's code into errors" OFF)
option(RESECTION_BUILD_PYTHON "Build the Python extension `resection` (pybind11; python/)" ON)
option(RESECTION_WITH_CERES "Build the bundle adjustment (needs Ceres; without it adjustBundle throws StsNotImplemented)" ON)

# ---- dependencies -------------------------------------------------------------------------------
# Imported targets put their include directories on the command line as -isystem, so warnings in
# OpenCV, Eigen, OpenGV, GoogleTest and benchmark headers stay silent.
find_package(OpenCV 4.6 REQUIRED core calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(RESECTION_WITH_CERES)
    find_package(Ceres 2.0 REQUIRED)  # imported target Ceres::ceres; the bundle adjustment only
endif()
if(RESECTION_BUILD_TESTS)
    find_package(opengv REQUIRED)  # imported target `opengv`; tests and perf only, never the library
elseif(RESECTION_BUILD_PERF)
    find_package(opengv QUIET)  # optional for perf: without it the OpenGV peers are not built
endif()
if(RESECTION_BUILD_TESTS)
    find_package(GTest REQUIRED)
    include(GoogleTest)
    enable_testing()
endif()
if(RESECTION_BUILD_PERF)
    find_package(benchmark REQUIRED)
endif()
if(RESECTION_BUILD_PYTHON)
    # Debian's /usr/bin/python3 has the numpy and cv2 the extension is used with; the `python3`
    # first on PATH may be another interpreter without them. pip/scikit-build-core set it.
    if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
        set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the extension")
    endif()
    find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
    # pybind11 of that interpreter first (pip's in an isolated build), else the system's CMake package
    execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pybind11; print(pybind11.get_cmake_dir())"
                    OUTPUT_VARIABLE _resection_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _resection_pybind11_rc ERROR_QUIET)
    if(_resection_pybind11_rc EQUAL 0 AND NOT pybind11_DIR)
        set(pybind11_DIR "${_resection_pybind11_dir}")
    endif()
    find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

# ---- flags --------------------------------------------------------------------------------------
if(RESECTION_SANITIZE)
    set(RESECTION_SANITIZE_FLAGS
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_compile_options(${RESECTION_SANITIZE_FLAGS})
    add_link_options(${RESECTION_SANITIZE_FLAGS})
    # Under ASan (__SANITIZE_ADDRESS__) Eigen stops trusting malloc's 16-byte alignment and
    # over-allocates with an offset (handmade_aligned_malloc), which changes its ABI: a block that
    # our sanitized code allocates and the non-sanitized libopengv frees (std::vector with
    # Eigen::aligned_allocator, instantiated in both) is a bad free. ASan's malloc is 16-byte
    # aligned on 64-bit targets, so keep Eigen's ordinary behaviour.
    if(CMAKE_SIZEOF_VOID_P EQUAL 8)
        add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
else()
    set(RESECTION_SANITIZE_FLAGS "")
endif()

# Warning flags for the targets of this project (not for the directory, so nothing else gets them).
function(resection_target_warnings target)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
        if(RESECTION_WARNINGS_AS_ERRORS)
            target_compile_options(${target} PRIVATE -Werror)
        endif()
    elseif(MSVC)
        target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${RESECTION_WARNINGS_AS_ERRORS}>:/WX>)
    endif()
endfunction()

# ---- targets ------------------------------------------------------------------------------------
add_subdirectory(modules/resection)
if(RESECTION_BUILD_TESTS)
    add_subdirectory(test)
endif()
if(RESECTION_BUILD_PERF)
    add_subdirectory(perf)
endif()
if(RESECTION_BUILD_SAMPLES)
    add_subdirectory(samples)
endif()
option(RESECTION_BUILD_APPS "Build and install the command-line programs (apps/: resection_block)" ON)
if(RESECTION_BUILD_APPS)
    add_subdirectory(apps)  # after test/: the end-to-end test of resection_test runs them
endif()
if(RESECTION_BUILD_PYTHON)
    add_subdirectory(python)  # <build>/python/resection: PYTHONPATH=<build>/python
endif()
option(RESECTION_BUILD_FUZZ "Build the fuzzer of the public API (test/fuzz/, ctest label fuzz)" OFF)
if(RESECTION_BUILD_FUZZ)
    enable_testing()
    add_subdirectory(test/fuzz)
endif()

# ---- documentation (optional) -------------------------------------------------------------------
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
    # Doxygen resolves @cite through bibtex (package texlive-binaries); without it the keys stay bare.
    find_program(RESECTION_BIBTEX bibtex)
    if(RESECTION_BIBTEX)
        set(RESECTION_DOXYGEN_BIB_FILES "${PROJECT_SOURCE_DIR}/modules/resection/doc/resection.bib")
    else()
        set(RESECTION_DOXYGEN_BIB_FILES "")
        message(STATUS "bibtex not found: the `doc` target leaves @cite keys unresolved")
    endif()
    configure_file(doc/Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/doc/Doxyfile" @ONLY)
    add_custom_target(doc
        COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/doc/Doxyfile"
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/doc"
        COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/doc/html/index.html"
        VERBATIM)
else()
    message(STATUS "Doxygen not found: no `doc` target")
endif()

message(STATUS "resection ${PROJECT_VERSION}: ${CMAKE_BUILD_TYPE}, OpenCV ${OpenCV_VERSION}, "
               "Eigen ${Eigen3_VERSION}, tests=${RESECTION_BUILD_TESTS}, perf=${RESECTION_BUILD_PERF}, "
               "samples=${RESECTION_BUILD_SAMPLES}, python=${RESECTION_BUILD_PYTHON}, "
               "sanitize=${RESECTION_SANITIZE}")
