# A test-only ParaView client plugin for TestGuiAbort.xml, built as a project of its own by
# the FractureGui-abort-helper test (so it is neither part of the main build nor installed).
# ParaView 5.11 cannot abort a filter from its GUI (see Plugin/pqFractureGuiAbort.h); the
# plugin supplies what 5.11 lacks and presses the real abort button during the run.
cmake_minimum_required(VERSION 3.16)
project(FractureGuiAbort LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ParaView 5.11 REQUIRED)
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
# The plugin lands in <build>/lib/plugins/FractureGuiAbort/FractureGuiAbort.so.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS _plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${_plugins}
  RUNTIME_DESTINATION "bin"
  LIBRARY_DESTINATION "lib"
  LIBRARY_SUBDIRECTORY "plugins")
