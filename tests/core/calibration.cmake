retrace_add_test(tst_chessboard_calibration
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_chessboard_calibration.cpp
                 LIBS core LABELS integration NEEDS_APP)
retrace_add_test(tst_camera_match SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_camera_match.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_calibration_coverage
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_calibration_coverage.cpp
                 LIBS core LABELS unit)
