# Route storage: route.json and images on disk, atomic saves, the teaching journal, the feature
# cache.
set(_route ${CMAKE_CURRENT_LIST_DIR})
foreach(_t roundtrip refusals atomic_save journal feature_cache)
  retrace_add_test(tst_route_${_t} SOURCES ${_route}/tst_route_${_t}.cpp ${_route}/RouteTestSupport.h
                   LIBS core opencv_core opencv_imgcodecs LABELS unit)
endforeach()
