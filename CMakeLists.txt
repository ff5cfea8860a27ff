cmake_minimum_required(VERSION 3.25)
project(Retrace VERSION 0.1.0 DESCRIPTION "Visual teach-and-replay navigation for mobile robots"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RetraceCompilerCache)
include(RetraceSanitizers)
include(RetraceLayering)
include(RetraceSources)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Concurrent Test
                                          LinguistTools)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d video videoio)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# zlib reads the gzip feature cache files before OpenCV parses them (Qt and OpenCV depend on it).
find_package(ZLIB REQUIRED)
find_package(SDL2 REQUIRED)
qt_standard_project_setup()

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(ui)
add_subdirectory(app)

# Every .cpp and .h of the four folders is in its folder's source list (explicit lists, no globs).
retrace_check_source_lists(core core hardware hardware ui ui app retrace)

# update_translations: lupdate over exactly what is compiled (the .qm files are built in ui/).
retrace_listed_sources(RETRACE_TRANSLATABLE_SOURCES core hardware ui retrace)
qt_add_lupdate(ui
  TS_FILES ${RETRACE_TS_FILES}
  SOURCES ${RETRACE_TRANSLATABLE_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  OPTIONS -no-obsolete -locations none)

enable_testing()
add_subdirectory(tests)

# core is the vision and homing logic: Qt Core at most, never Qt Gui or Widgets.
retrace_forbid_links(core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::Charts Qt::Gui Qt::Widgets)

include(RetraceFormat)
