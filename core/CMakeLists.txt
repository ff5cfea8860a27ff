# core: the vision and homing logic. std, OpenCV, Eigen and Qt Core only (see RetraceLayering).
file(GLOB_RECURSE RETRACE_CORE_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(core STATIC ${RETRACE_CORE_SOURCES})
target_include_directories(core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(ZLIB REQUIRED)  # feature cache stamps (FeatureCache.cpp); OpenCV links it anyway
target_link_libraries(core
  PUBLIC Qt6::Core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_calib3d opencv_video
          Eigen3::Eigen ZLIB::ZLIB)
# Headers of core that expose cv:: types include OpenCV themselves; consumers need its include path.
target_include_directories(core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
