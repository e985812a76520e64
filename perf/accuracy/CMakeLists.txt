# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# The accuracy suite (issue 7): accuracy_p3p runs every P3P solver beside its peers on the same
# large instance sets and writes CSV + Markdown tables; plot_accuracy.py draws the PNGs and
# run.sh does both into doc/accuracy/. Not part of the default tests: ctest only gets a smoke run
# (label perf, a few seconds). OpenGV is optional here: without it its columns are skipped.
# accuracy_relative and accuracy_intersection do the same for the relative orientation and the
# twin P4P intersection on smaller sets.
find_package(Threads REQUIRED)
foreach(name IN ITEMS accuracy_p3p accuracy_relative accuracy_intersection)
    add_executable(${name} ${name}.cpp)
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/test/common")
    target_link_libraries(${name} PRIVATE opencv_resection_internal opencv_core opencv_calib3d
                                          Eigen3::Eigen Threads::Threads)
    if(TARGET opengv)
        target_link_libraries(${name} PRIVATE opengv)
        target_compile_definitions(${name} PRIVATE RESECTION_HAVE_OPENGV=1)
    endif()
    resection_target_warnings(${name})
endforeach()

if(RESECTION_BUILD_TESTS)
    # Tiny sets (2,000 General instances per noise level, 200 per family / cylinder row) into the
    # build folder: the program runs end to end and writes its tables.
    set(_smoke_dir "${CMAKE_CURRENT_BINARY_DIR}/smoke")
    file(MAKE_DIRECTORY "${_smoke_dir}")
    add_test(NAME perf_smoke.accuracy_p3p
             COMMAND accuracy_p3p --smoke --threads 2 --out "${_smoke_dir}")
    set_tests_properties(perf_smoke.accuracy_p3p PROPERTIES TIMEOUT 300 LABELS perf)
    add_test(NAME perf_smoke.accuracy_relative
             COMMAND accuracy_relative --smoke --threads 2 --out "${_smoke_dir}")
    set_tests_properties(perf_smoke.accuracy_relative PROPERTIES TIMEOUT 300 LABELS perf)
    add_test(NAME perf_smoke.accuracy_intersection
             COMMAND accuracy_intersection --smoke --threads 2 --out "${_smoke_dir}")
    set_tests_properties(perf_smoke.accuracy_intersection PROPERTIES TIMEOUT 300 LABELS perf)
endif()
