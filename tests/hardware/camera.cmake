retrace_add_test(tst_camera_streams SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_camera_streams.cpp
                 LIBS hardware LABELS unit)
retrace_add_test(tst_camera_watchdog SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_camera_watchdog.cpp
                 LIBS hardware LABELS unit)
