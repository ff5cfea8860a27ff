retrace_add_test(tst_chessboard_calibration SOURCES tst_chessboard_calibration.cpp
                 LIBS core LABELS integration NEEDS_APP)
retrace_add_test(tst_calibration_coverage SOURCES tst_calibration_coverage.cpp
                 LIBS core LABELS unit)
