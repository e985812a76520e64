# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Sample programs: one executable per samples/*.cpp, built into <build>/samples/. They use the
# public API only and link the shared library, as an application would.
file(GLOB RESECTION_SAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT RESECTION_SAMPLE_SOURCES)
    message(STATUS "samples/: no .cpp yet")
    return()
endif()

foreach(source IN LISTS RESECTION_SAMPLE_SOURCES)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}")
    target_link_libraries(${name} PRIVATE opencv_resection::opencv_resection ${OpenCV_LIBS})
    resection_target_warnings(${name})
endforeach()
# The synthetic calibration block of Hattori & Seki 5.(2) is the samples' embedded data.
foreach(name IN ITEMS block_orientation bundle_calibration)
    if(TARGET ${name})
        # (its portable noise comes from the module's header-only generator, src/random.hpp)
        target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/test/common"
                                   "${PROJECT_SOURCE_DIR}/modules/resection/src")
    endif()
endforeach()

# The demo of ./scripts/demo.sh, also run by ctest: the paper's embedded data.
if(RESECTION_BUILD_TESTS AND TARGET aachen_resection)
    add_test(NAME sample.aachen_resection
             COMMAND aachen_resection "${PROJECT_SOURCE_DIR}/test/data/zeng_wang_1992_examples.json")
    set_tests_properties(sample.aachen_resection PROPERTIES TIMEOUT 120 LABELS sample)
endif()
if(RESECTION_BUILD_TESTS AND TARGET block_orientation)
    add_test(NAME sample.block_orientation COMMAND block_orientation 0.5 1)
    set_tests_properties(sample.block_orientation PROPERTIES TIMEOUT 120 LABELS sample)
endif()
# The self-calibration of the same block (Table 2); without Ceres adjustBundle only throws.
if(RESECTION_BUILD_TESTS AND RESECTION_WITH_CERES AND TARGET bundle_calibration)
    add_test(NAME sample.bundle_calibration COMMAND bundle_calibration 0.1 1)
    set_tests_properties(sample.bundle_calibration PROPERTIES TIMEOUT 120 LABELS sample)
endif()
