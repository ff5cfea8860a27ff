# hardware: every source of frames and every actuator, the simulator (hardware/sim) included.
file(GLOB_RECURSE RETRACE_HARDWARE_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(hardware STATIC ${RETRACE_HARDWARE_SOURCES})
target_include_directories(hardware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hardware
  PUBLIC core Qt6::Core opencv_core
  PRIVATE Qt6::SerialPort opencv_imgproc opencv_imgcodecs opencv_videoio)

# The built-in worlds (builtin:NAME), embedded as Qt resources under :/worlds.
file(GLOB RETRACE_BUILTIN_WORLDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/worlds/*.json)
qt_add_resources(hardware retrace_worlds
  PREFIX /worlds
  BASE ${PROJECT_SOURCE_DIR}/resources/worlds
  FILES ${RETRACE_BUILTIN_WORLDS})
