# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# The resection module. Two ways in:
#  - inside an OpenCV source build (cmake -DOPENCV_EXTRA_MODULES_PATH=<repo>/modules <opencv>):
#    OpenCV's own module machinery, which also generates cv2.resection from the CV_EXPORTS_W API;
#  - the standalone build of this repository (top-level CMakeLists.txt): the library
#    opencv_resection, installed with a CMake package (find_package(opencv_resection)).
# Nothing outside this folder is needed by the library itself; OpenGV is for tests and perf only.

if(COMMAND ocv_define_module)
    # OpenCV found Eigen before scanning the modules: HAVE_EIGEN, and either the imported target
    # Eigen3::Eigen (already on OPENCV_LINKER_LIBS) or EIGEN_INCLUDE_PATH.
    if(NOT HAVE_EIGEN)
        message(STATUS "opencv_resection: disabled (needs Eigen: WITH_EIGEN=ON and Eigen 3 found)")
        ocv_module_disable(resection)  # returns
    endif()
    if(EIGEN_INCLUDE_PATH)
        ocv_include_directories("${EIGEN_INCLUDE_PATH}")
    endif()
    ocv_define_module(resection opencv_core opencv_calib3d WRAP python)
    # The sources are C++17 (std::clamp, aggregates with default member initialisers) while OpenCV
    # 4.x builds its modules as C++11; the public headers stay C++11 (cv2.cpp includes them).
    set_target_properties(${the_module} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    if(TARGET Eigen3::Eigen)
        ocv_target_link_libraries(${the_module} PRIVATE Eigen3::Eigen)
    endif()
    # The bundle adjustment needs Ceres (as opencv_contrib's sfm module); without it adjustBundle()
    # throws StsNotImplemented.
    find_package(Ceres 2.0 QUIET)
    if(Ceres_FOUND)
        ocv_target_link_libraries(${the_module} PRIVATE Ceres::ceres)
        target_compile_definitions(${the_module} PRIVATE RESECTION_HAVE_CERES=1)
        message(STATUS "opencv_resection: bundle adjustment with Ceres ${Ceres_VERSION}")
    else()
        message(STATUS "opencv_resection: Ceres not found, adjustBundle() is not available")
    endif()
    return()
endif()

# ---- standalone build ---------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RESECTION_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/opencv4" CACHE STRING
    "Where opencv2/resection*.hpp are installed, relative to the prefix (next to OpenCV's)")
set(RESECTION_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/opencv_resection" CACHE STRING
    "Where the CMake package opencv_resection is installed, relative to the prefix")

file(GLOB _resection_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB _resection_private_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp")
file(GLOB_RECURSE _resection_public_headers CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp")
if(NOT _resection_sources)
    message(FATAL_ERROR "modules/resection/src/ holds no .cpp file")
endif()

# The sources are compiled once, as OpenCV compiles its modules: position-independent, hidden
# visibility, CVAPI_EXPORTS, so only CV_EXPORTS symbols leave the shared library (a missing
# CV_EXPORTS shows up here, not first in an OpenCV build).
add_library(opencv_resection_objects OBJECT
            ${_resection_sources} ${_resection_private_headers} ${_resection_public_headers})
set_target_properties(opencv_resection_objects PROPERTIES
                      POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(opencv_resection_objects PRIVATE CVAPI_EXPORTS)
target_include_directories(opencv_resection_objects PRIVATE
                           "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(opencv_resection_objects PRIVATE opencv_core opencv_calib3d Eigen3::Eigen)
if(TARGET Ceres::ceres)
    target_link_libraries(opencv_resection_objects PRIVATE Ceres::ceres)
    target_compile_definitions(opencv_resection_objects PRIVATE RESECTION_HAVE_CERES=1)
endif()
resection_target_warnings(opencv_resection_objects)

# The public shared library (Eigen is a private, header-only dependency: not propagated).
add_library(opencv_resection SHARED $<TARGET_OBJECTS:opencv_resection_objects>)
add_library(opencv_resection::opencv_resection ALIAS opencv_resection)
target_include_directories(opencv_resection PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${RESECTION_INSTALL_INCLUDEDIR}>)
target_link_libraries(opencv_resection PUBLIC opencv_core opencv_calib3d)
if(TARGET Ceres::ceres)
    target_link_libraries(opencv_resection PRIVATE Ceres::ceres)
endif()
set_target_properties(opencv_resection PROPERTIES
                      EXPORT_NAME opencv_resection
                      VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# The same objects as a static archive for the tests and benchmarks, which also call the internal
# kernels (src/*_core.hpp) that the shared library does not export. Not installed.
if(RESECTION_BUILD_TESTS OR RESECTION_BUILD_PERF)
    add_library(opencv_resection_internal STATIC $<TARGET_OBJECTS:opencv_resection_objects>)
    target_include_directories(opencv_resection_internal PUBLIC
                               "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/src")
    target_link_libraries(opencv_resection_internal PUBLIC opencv_core opencv_calib3d Eigen3::Eigen)
    if(TARGET Ceres::ceres)
        target_link_libraries(opencv_resection_internal PUBLIC Ceres::ceres)
    endif()
endif()

# ---- install + CMake package --------------------------------------------------------------------
install(TARGETS opencv_resection EXPORT opencv_resectionTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/"
        DESTINATION "${RESECTION_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT opencv_resectionTargets
        NAMESPACE opencv_resection::
        FILE opencv_resectionTargets.cmake
        DESTINATION "${RESECTION_INSTALL_CMAKEDIR}")

set(RESECTION_OPENCV_MIN_VERSION 4.6)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfig.cmake.in" [=[
# CMake package of the resection module: find_package(opencv_resection) gives the imported target
# opencv_resection::opencv_resection (headers <opencv2/resection.hpp>, links OpenCV core+calib3d).
@PACKAGE_INIT@

include(CMakeFindDependencyMacro)
find_dependency(OpenCV @RESECTION_OPENCV_MIN_VERSION@ COMPONENTS core calib3d)

include("${CMAKE_CURRENT_LIST_DIR}/opencv_resectionTargets.cmake")
check_required_components(opencv_resection)
]=])
configure_package_config_file(
    "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfig.cmake"
    INSTALL_DESTINATION "${RESECTION_INSTALL_CMAKEDIR}")
write_basic_package_version_file(
    "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfigVersion.cmake"
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMinorVersion)  # 0.x: a minor release may break the API
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/opencv_resectionConfigVersion.cmake"
        DESTINATION "${RESECTION_INSTALL_CMAKEDIR}")
