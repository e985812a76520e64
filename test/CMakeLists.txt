# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# GoogleTest suite: one executable from every test/test_*.cpp, each test registered with ctest.
file(GLOB RESECTION_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
file(GLOB RESECTION_TEST_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/common/*.hpp")

if(RESECTION_TEST_SOURCES)
    add_executable(resection_test ${RESECTION_TEST_SOURCES} ${RESECTION_TEST_HEADERS})
    # opencv_resection_internal: the library's own objects, including the internal kernels of
    # modules/resection/src (its include directory comes with it).
    target_include_directories(resection_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/common")
    target_link_libraries(resection_test PRIVATE
                          opencv_resection_internal opencv_core opencv_calib3d Eigen3::Eigen opengv
                          GTest::gmock GTest::gtest_main)
    target_compile_definitions(resection_test PRIVATE
                               RESECTION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    resection_target_warnings(resection_test)
    # test_bundle_chessboard.cpp reads opencv-doc's chessboard images (imread, cornerSubPix)
    if(TARGET opencv_imgcodecs AND TARGET opencv_imgproc)
        target_link_libraries(resection_test PRIVATE opencv_imgcodecs opencv_imgproc)
        target_compile_definitions(resection_test PRIVATE RESECTION_TEST_HAVE_IMGCODECS)
    endif()
    # Two ctest labels over the one executable (ctest -L unit, ctest -L statistical; scripts/test.sh
    # runs both):
    #  - statistical: the tests whose verdict is a statistic of a seeded random sample (a success
    #    rate, a count against a peer or a bound, a median, an RMS, a coverage, a chi-square) and
    #    the random sweeps slower than a second; their bounds were measured on that sample. They
    #    are the GoogleTest filter patterns below (check_labels.cmake fails when one names no test).
    #  - unit: every other test, fast and deterministic: each case is checked on its own, exactly
    #    or to a tolerance.
    set(RESECTION_STATISTICAL_TESTS
        PnPRansacSweep.*
        PnPRansacCrossCheck.*
        PnPRansacOptions.FourthPointCheckAgreesAndCutsTheModelsScored
        P3PRandom.EverythingAPeerSolvesWeSolveToo
        P3PDangerCylinder.*
        P3PApproximate.RecoversNoisyPosesNearTheDangerCylinder
        P3PApproximate.FindsAtLeastWhatP3PKneipFindsAtOnePixel
        P3PConditioning.FallsInProportionToTheDistanceFromTheCylinder
        RelativeOrientation.NoisyPairsAtLeastAsGoodAsFivePoint
        RelativeOrientation.PlanarScenesClearResultAndAtLeastFivePoint
        RelativeRansac.OutliersAtLeastAsFindEssentialMat
        RansacEngine.LoopFindsAnOutlierFreeSampleWithTheRequestedConfidence
        RansacSprt.GoodModelsAreRejectedWithinWaldsBoundAndBadOnesQuickly
        BundleSynthetic.ControlDatumMatchesTheTruthWithinThreeSigmaIn95PercentOfSeeds
        TwinP4PNoise.*
        TwinP4PTheodolite.NoisyDirectionsAcrossTheHorizon
        RotationAngles.MillionUniformRotationsRoundTrip
        RandomSplitMix64.BoundedDrawIsInRangeAndUniform
        RandomSplitMix64.SamplesAreUniformOverIndicesAndDistinct
        CalibrationBlock.NoiseHasTheRequestedSigma)
    list(JOIN RESECTION_STATISTICAL_TESTS ":" _statistical)
    # Listed when ctest runs (not at build time), so a crash at start-up fails a test, not the build.
    gtest_discover_tests(resection_test
                         TEST_FILTER "-${_statistical}"
                         DISCOVERY_MODE PRE_TEST
                         DISCOVERY_TIMEOUT 120
                         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                         PROPERTIES TIMEOUT 600 LABELS unit)
    gtest_discover_tests(resection_test
                         TEST_FILTER "${_statistical}"
                         DISCOVERY_MODE PRE_TEST
                         DISCOVERY_TIMEOUT 120
                         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                         PROPERTIES TIMEOUT 600 LABELS statistical)
    add_test(NAME resection_test_labels
             COMMAND "${CMAKE_COMMAND}" "-DTEST_EXECUTABLE=$<TARGET_FILE:resection_test>"
                     "-DPATTERNS=${_statistical}" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake")
    set_tests_properties(resection_test_labels PROPERTIES TIMEOUT 120 LABELS unit)
else()
    message(STATUS "test/: no test_*.cpp yet: resection_test not built")
endif()

# Install this build into a scratch prefix, then configure, build and run test/consumer/ against it
# with find_package(opencv_resection): checks the installed headers, library and CMake package.
string(JOIN " " _consumer_flags ${RESECTION_SANITIZE_FLAGS})
add_test(NAME consumer_project
         COMMAND "${CMAKE_COMMAND}"
                 "-DRESECTION_BUILD_DIR=${PROJECT_BINARY_DIR}"
                 "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
                 "-DCONSUMER_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer"
                 "-DCONSUMER_GENERATOR=${CMAKE_GENERATOR}"
                 "-DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
                 "-DCONSUMER_CONFIG=$<CONFIG>"
                 "-DCONSUMER_CXX_FLAGS=${_consumer_flags}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake")
set_tests_properties(consumer_project PROPERTIES TIMEOUT 600 LABELS packaging)

# The C++ side of the Python suite's bit-for-bit comparison (test/python/cpp_reference.cpp): the
# public API only, run by test/python/test_resection.py (found through RESECTION_CPP_REFERENCE or
# <build>/test/resection_cpp_reference) and by perf/bench_python.py.
add_executable(resection_cpp_reference "${CMAKE_CURRENT_SOURCE_DIR}/python/cpp_reference.cpp")
target_include_directories(resection_cpp_reference PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(resection_cpp_reference PRIVATE opencv_resection opencv_core Eigen3::Eigen)
resection_target_warnings(resection_cpp_reference)
