# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Google Benchmark programs: one executable per perf/perf_*.cpp (main() from ratio_reporter.hpp),
# built into <build>/perf/. They share the problem generators in test/common with the tests and
# print the ratios of perf/peers.json after their tables. perf/run.sh runs them all into JSON;
# perf/compare.py compares such a run with perf/baselines/*.json (see doc/perf.md).
# OpenGV is optional here: without it its peers are not built, and compare.py skips their rows.
if(TARGET opengv)
    set(RESECTION_PERF_HAVE_OPENGV 1)
else()
    set(RESECTION_PERF_HAVE_OPENGV 0)
    message(STATUS "perf/: OpenGV not found, its peers are not built")
endif()
file(GLOB RESECTION_PERF_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/perf_*.cpp")
if(NOT RESECTION_PERF_SOURCES)
    message(STATUS "perf/: no perf_*.cpp yet")
    return()
endif()

foreach(source IN LISTS RESECTION_PERF_SOURCES)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}")
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/test/common")
    # opencv_resection_internal: the library's objects, internal kernels of modules/resection/src too.
    target_link_libraries(${name} PRIVATE
                          opencv_resection_internal opencv_core opencv_calib3d Eigen3::Eigen
                          benchmark::benchmark)
    if(RESECTION_PERF_HAVE_OPENGV)
        target_link_libraries(${name} PRIVATE opengv)
    endif()
    target_compile_definitions(${name} PRIVATE
                               RESECTION_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data"
                               RESECTION_PERF_PEERS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/peers.json"
                               RESECTION_PERF_HAVE_OPENGV=${RESECTION_PERF_HAVE_OPENGV})
    resection_target_warnings(${name})
    if(RESECTION_BUILD_TESTS)
        # A smoke run (every benchmark, very briefly), so a broken benchmark fails ctest.
        # Google Benchmark 1.7: --benchmark_min_time takes seconds as a plain number.
        # perf_pnp_ransac's accuracy pass runs every solver on 20 scenes of each row (about five
        # minutes at 80-95 % outliers): the smoke run keeps two.
        set(_smoke_args --benchmark_min_time=0.01)
        if(name STREQUAL "perf_pnp_ransac")
            list(APPEND _smoke_args --accuracy_scenes=2)
        endif()
        add_test(NAME perf_smoke.${name} COMMAND ${name} ${_smoke_args})
        set_tests_properties(perf_smoke.${name} PROPERTIES TIMEOUT 600 LABELS perf)
    endif()
endforeach()

if(RESECTION_BUILD_TESTS)
    # perf/compare.py (stdlib only) against synthesised runs made from a stored baseline: an
    # injected 2x slowdown is flagged and named, an identical run passes, missing rows are skipped.
    if(Python_EXECUTABLE)
        set(_resection_perf_python "${Python_EXECUTABLE}")
    elseif(EXISTS /usr/bin/python3)
        set(_resection_perf_python /usr/bin/python3)
    else()
        find_program(_resection_perf_python NAMES python3 REQUIRED)
    endif()
    add_test(NAME perf_compare
             COMMAND "${_resection_perf_python}" "${CMAKE_CURRENT_SOURCE_DIR}/test_compare.py")
    set_tests_properties(perf_compare PROPERTIES TIMEOUT 120 LABELS perf)
endif()
add_subdirectory(accuracy)
