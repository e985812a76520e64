# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Fuzzer of the public API (issue 11): one structured generator + oracle (resection_fuzz_core),
# two front ends over it:
#  - resection_fuzz_random: standalone, seeded (splitmix64), any compiler; forked runner with a
#    watchdog, table of counts, reproducers; also replays tape files (test/fuzz/regressions/);
#  - resection_fuzz: libFuzzer target (Clang only), linked with its own static copy of the library
#    compiled with -fsanitize=fuzzer-no-link (coverage; with RESECTION_SANITIZE also address and
#    undefined), so that the standalone driver and ctest keep the uninstrumented-for-coverage
#    (about 5x faster) shared library.
# See README.md here for the tape format.
find_package(Threads REQUIRED)

set(_fuzz_core_sources
    fuzz_oracle.cpp fuzz_args.cpp fuzz_outputs.cpp fuzz_scene.cpp fuzz_entries.cpp
    fuzz_p3p.cpp fuzz_critical.cpp fuzz_pnp_ransac.cpp fuzz_relative.cpp fuzz_relative_rt.cpp
    fuzz_twin_p4p.cpp fuzz_absolute.cpp fuzz_angles.cpp fuzz_block.cpp fuzz_orient_block.cpp fuzz_bundle.cpp fuzz_files.cpp
    fuzz_block_io.cpp fuzz_bundle_io.cpp)
set(_fuzz_core_headers
    fuzz_tape.hpp fuzz_oracle.hpp fuzz_args.hpp fuzz_scene.hpp fuzz_entries.hpp fuzz_relative.hpp
    fuzz_block.hpp fuzz_files.hpp)
# The generator and oracle use the public API only (headers here; each front end links a library).
add_library(resection_fuzz_core STATIC ${_fuzz_core_sources} ${_fuzz_core_headers})
target_include_directories(resection_fuzz_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                           "${PROJECT_SOURCE_DIR}/modules/resection/include")
target_link_libraries(resection_fuzz_core PUBLIC opencv_core opencv_calib3d)
resection_target_warnings(resection_fuzz_core)

add_executable(resection_fuzz_random
               fuzz_random.cpp fuzz_driver.cpp fuzz_driver.hpp fuzz_sanitizer_options.cpp)
# The shared library, as a user links it.
target_link_libraries(resection_fuzz_random PRIVATE resection_fuzz_core opencv_resection
                      Threads::Threads)
resection_target_warnings(resection_fuzz_random)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    option(RESECTION_FUZZ_LIBFUZZER "Build the libFuzzer target resection_fuzz (Clang)" ON)
else()
    set(RESECTION_FUZZ_LIBFUZZER OFF)
endif()
if(RESECTION_FUZZ_LIBFUZZER)
    # The library's own sources, include directories and definitions, read from its object target.
    get_target_property(_lib_sources opencv_resection_objects SOURCES)
    list(FILTER _lib_sources INCLUDE REGEX "\\.cpp$")
    add_library(resection_fuzz_library STATIC ${_lib_sources})
    target_include_directories(resection_fuzz_library PRIVATE
                               $<TARGET_PROPERTY:opencv_resection_objects,INCLUDE_DIRECTORIES>)
    target_compile_definitions(resection_fuzz_library PRIVATE
                               $<TARGET_PROPERTY:opencv_resection_objects,COMPILE_DEFINITIONS>)
    target_link_libraries(resection_fuzz_library PUBLIC opencv_core opencv_calib3d Eigen3::Eigen)
    if(TARGET Ceres::ceres)  # the bundle adjustment's sources (RESECTION_HAVE_CERES)
        target_link_libraries(resection_fuzz_library PUBLIC Ceres::ceres)
    endif()
    target_compile_options(resection_fuzz_library PRIVATE -fsanitize=fuzzer-no-link)

    add_executable(resection_fuzz fuzz_libfuzzer.cpp fuzz_sanitizer_options.cpp)
    target_compile_options(resection_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_options(resection_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(resection_fuzz PRIVATE resection_fuzz_core resection_fuzz_library)
    resection_target_warnings(resection_fuzz)
endif()

# ctest: a short seeded run over every entry point, and the replay of every stored reproducer.
# The per-call limit is 1 s; ASan+UBSan builds run these solvers 10-40x slower: 10 s there.
set(RESECTION_FUZZ_SMOKE_CALLS 200 CACHE STRING "Calls per entry point of the ctest fuzz smoke run")
if(RESECTION_SANITIZE)
    set(_fuzz_timeout_ms 10000)
else()
    set(_fuzz_timeout_ms 1000)
endif()
add_test(NAME fuzz_random_smoke
         COMMAND resection_fuzz_random --seed 1 --calls ${RESECTION_FUZZ_SMOKE_CALLS}
                 --timeout-ms ${_fuzz_timeout_ms})
add_test(NAME fuzz_regressions
         COMMAND resection_fuzz_random --timeout-ms ${_fuzz_timeout_ms}
                 --replay "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
set_tests_properties(fuzz_random_smoke fuzz_regressions PROPERTIES TIMEOUT 1800 LABELS fuzz)
# Uninitialised reads that never reach a result (the sanitizers do not see them): the replay under
# valgrind memcheck, whose first error ends the runner; counted as a crash of that tape.
find_program(RESECTION_VALGRIND valgrind)
if(RESECTION_VALGRIND AND NOT RESECTION_SANITIZE)
    add_test(NAME fuzz_regressions_valgrind
             COMMAND "${RESECTION_VALGRIND}" -q --error-exitcode=99 --exit-on-first-error=yes
                     $<TARGET_FILE:resection_fuzz_random> --timeout-ms 60000
                     --replay "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
    set_tests_properties(fuzz_regressions_valgrind PROPERTIES TIMEOUT 3600 LABELS fuzz)
endif()
