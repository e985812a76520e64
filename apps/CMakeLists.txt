# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
# Command-line programs (standalone build only; an OpenCV in-tree build does not build them). They
# use the public API only, link the shared library, and are installed to <prefix>/bin.
include(GNUInstallDirs)

# resection_block: orients a block file and writes the result (and a COLMAP model); doc/block_io.md.
add_executable(resection_block "${CMAKE_CURRENT_SOURCE_DIR}/resection_block/resection_block.cpp")
target_link_libraries(resection_block PRIVATE opencv_resection::opencv_resection ${OpenCV_LIBS})
resection_target_warnings(resection_block)
# Installed next to the library: find it relative to the program wherever the prefix is.
set_target_properties(resection_block PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS resection_block RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The end-to-end test of test/test_block_io_cli.cpp runs the program it finds here.
if(TARGET resection_test)
    add_dependencies(resection_test resection_block)
    target_compile_definitions(resection_test PRIVATE
                               RESECTION_BLOCK_APP="$<TARGET_FILE:resection_block>")
endif()
