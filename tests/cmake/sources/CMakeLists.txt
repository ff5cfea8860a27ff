# Fixture for retrace_check_source_lists (cmake/RetraceSources.cmake): lib/ holds Alpha.cpp,
# Alpha.h and sub/Beta.cpp. CASE=clean lists all three; CASE=forgotten leaves sub/Beta.cpp out;
# CASE=missing also lists sub/Gone.cpp, which does not exist.
cmake_minimum_required(VERSION 3.25)
project(SourceListFixture LANGUAGES NONE)
include(${RETRACE_CMAKE_DIR}/RetraceSources.cmake)
add_subdirectory(lib)
retrace_check_source_lists(lib fixture_lib)
message(STATUS "source-list fixture: every file is listed")
