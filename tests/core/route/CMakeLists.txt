# Route storage: route.json and images on disk, atomic saves, the teaching journal, the feature
# cache, crafted route files, and the camera a route was taught with.
set(_support ${PROJECT_SOURCE_DIR}/tests/support)
foreach(_t roundtrip refusals atomic_save journal feature_cache)
  retrace_add_test(tst_route_${_t} SOURCES tst_route_${_t}.cpp ${_support}/SyntheticRoutes.h
                   LIBS core opencv_core opencv_imgcodecs LABELS unit)
endforeach()
target_sources(tst_route_atomic_save PRIVATE ScriptedFileSystem.h)
target_sources(tst_route_journal PRIVATE ScriptedFileSystem.h)
# Crafted input files (issue 14): routes and feature caches built from them.
retrace_add_test(tst_route_input
                 SOURCES tst_route_input.cpp ${_support}/InputReproducers.h
                         ${_support}/SyntheticRoutes.h
                 LIBS core opencv_core opencv_imgcodecs ZLIB::ZLIB LABELS unit)
retrace_add_test(tst_camera_match SOURCES tst_camera_match.cpp LIBS core LABELS unit)
