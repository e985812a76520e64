# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# The standalone Python extension: package `resection` = resection/__init__.py + _resection.so
# (pybind11), laid out in <build>/python/resection so that PYTHONPATH=<build>/python imports it,
# and installed (component `python`) by `pip install .` through scikit-build-core.
# The module's sources are linked into the extension (no libopencv_resection.so to ship); it links
# the system OpenCV (core, calib3d) that Debian's cv2 also uses, so one OpenCV is in the process.

set(_py_gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(_py_pkg "${CMAKE_BINARY_DIR}/python/resection")
set(_py_headers
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/p3p.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/ransac.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/pnp_ransac.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/twin_p4p.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/relative_orientation.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/absolute_orientation.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/angles.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/block.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/block_io.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/bundle.hpp"
    "${PROJECT_SOURCE_DIR}/modules/resection/include/opencv2/resection/bundle_io.hpp")

# Docstrings, cv2-style signatures and the type stub, from the Doxygen comments of the headers.
add_custom_command(
    OUTPUT "${_py_gen}/api_generated.inc" "${_py_gen}/__init__.pyi"
    COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/gen_api.py" "${_py_gen}" ${_py_headers}
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gen_api.py" ${_py_headers}
    COMMENT "resection Python: API tables and stub from the headers"
    VERBATIM)

pybind11_add_module(resection_python MODULE NO_EXTRAS  # no LTO: it only slows the link
                    src/module.cpp src/dispatch.cpp src/module_p3p.cpp src/module_pnp_ransac.cpp
                    src/module_relative_orientation.cpp src/module_absolute_orientation.cpp
                    src/module_angles.cpp src/module_twin_p4p.cpp src/module_block.cpp
                    src/module_bundle.cpp src/convert.cpp src/convert_mat.cpp
                    src/api.hpp src/bindings.hpp src/call.hpp src/convert.hpp src/dispatch.hpp
                    src/structs.hpp
                    "${_py_gen}/api_generated.inc"
                    $<TARGET_OBJECTS:opencv_resection_objects>)
set_target_properties(resection_python PROPERTIES
                      OUTPUT_NAME _resection
                      LIBRARY_OUTPUT_DIRECTORY "${_py_pkg}"
                      LIBRARY_OUTPUT_DIRECTORY_RELEASE "${_py_pkg}"
                      LIBRARY_OUTPUT_DIRECTORY_DEBUG "${_py_pkg}"
                      LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO "${_py_pkg}"
                      LIBRARY_OUTPUT_DIRECTORY_MINSIZEREL "${_py_pkg}")
target_include_directories(resection_python PRIVATE
                           "${PROJECT_SOURCE_DIR}/modules/resection/include"
                           "${CMAKE_CURRENT_SOURCE_DIR}/src" "${_py_gen}")
target_compile_definitions(resection_python PRIVATE RESECTION_VERSION="${PROJECT_VERSION}")
target_link_libraries(resection_python PRIVATE opencv_core opencv_calib3d Eigen3::Eigen)
if(TARGET Ceres::ceres)
    # the bundle adjustment's objects (RESECTION_HAVE_CERES) need Ceres at link time
    target_link_libraries(resection_python PRIVATE Ceres::ceres)
endif()
resection_target_warnings(resection_python)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    # Export only the module's init function (the linked-in cv::resection symbols stay private, so
    # they cannot interpose on a cv2 that was itself built with the module).
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/exports.map" "{ global: PyInit__resection; local: *; };\n")
    target_link_options(resection_python PRIVATE
                        "-Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/exports.map")
endif()

# The pure-Python part and the stub next to the extension (copied again when they change).
add_custom_command(
    OUTPUT "${_py_pkg}/__init__.py" "${_py_pkg}/__init__.pyi" "${_py_pkg}/py.typed"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${_py_pkg}"
    COMMAND "${CMAKE_COMMAND}" -E copy
            "${CMAKE_CURRENT_SOURCE_DIR}/resection/__init__.py" "${_py_gen}/__init__.pyi" "${_py_pkg}/"
    COMMAND "${CMAKE_COMMAND}" -E touch "${_py_pkg}/py.typed"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/resection/__init__.py" "${_py_gen}/__init__.pyi"
    VERBATIM)
add_custom_target(resection_python_files
                  DEPENDS "${_py_pkg}/__init__.py" "${_py_pkg}/__init__.pyi" "${_py_pkg}/py.typed")
add_dependencies(resection_python resection_python_files)

# Wheel contents (scikit-build-core installs only the component `python`, into site-packages).
if(SKBUILD)
    install(TARGETS resection_python LIBRARY DESTINATION resection COMPONENT python)
    install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/resection/__init__.py" "${_py_gen}/__init__.pyi"
            DESTINATION resection COMPONENT python)
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/py.typed" "")
    install(FILES "${CMAKE_CURRENT_BINARY_DIR}/py.typed" DESTINATION resection COMPONENT python)
endif()

# A smoke run of the built package (the pytest suite of test/python/ runs from scripts/test.sh).
if(RESECTION_BUILD_TESTS)
    add_test(NAME python_smoke
             COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tools/smoke.py"
                     "${PROJECT_SOURCE_DIR}/test/data/zeng_wang_1992_examples.json")
    set(_py_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
    if(RESECTION_SANITIZE)
        # An ASan-instrumented extension in an uninstrumented interpreter: the runtime must be
        # loaded first; the interpreter's own allocations are not ours to report as leaks.
        # libstdc++ too, or ASan's __cxa_throw interceptor finds no real one (python is C).
        execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
                        OUTPUT_VARIABLE _py_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
        execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so
                        OUTPUT_VARIABLE _py_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
        list(APPEND _py_env "LD_PRELOAD=${_py_asan}:${_py_stdcxx}" "ASAN_OPTIONS=detect_leaks=0")
    endif()
    set_tests_properties(python_smoke PROPERTIES ENVIRONMENT "${_py_env}" LABELS python)
endif()
