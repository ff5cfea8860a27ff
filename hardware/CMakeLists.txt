# hardware: every source of frames and every actuator, the simulator (hardware/sim) included.
file(GLOB_RECURSE RETRACE_HARDWARE_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(hardware STATIC ${RETRACE_HARDWARE_SOURCES})
target_include_directories(hardware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hardware
  PUBLIC core Qt6::Core opencv_core
  PRIVATE Qt6::SerialPort opencv_imgproc opencv_imgcodecs opencv_videoio)
