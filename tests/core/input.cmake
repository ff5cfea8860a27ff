# Crafted input files (issue 14): the one reader of user files, image headers, nesting bounds,
# and routes, caches, calibration files and worlds built from them.
set(_input ${CMAKE_CURRENT_LIST_DIR})
retrace_add_test(tst_input_files
                 SOURCES ${_input}/tst_input_files.cpp ${_input}/InputReproducers.h
                 LIBS core opencv_core opencv_imgcodecs ZLIB::ZLIB LABELS unit)
retrace_add_test(tst_route_input
                 SOURCES ${_input}/tst_route_input.cpp ${_input}/InputReproducers.h
                         ${_input}/RouteTestSupport.h
                 LIBS core opencv_core opencv_imgcodecs ZLIB::ZLIB LABELS unit)
