# The calibration wizard (ui/calibration); calibration from an image folder (issue 13).
retrace_add_test(tst_calibration_wizard SOURCES tst_calibration_wizard.cpp LIBS ui LABELS gui)
retrace_add_test(tst_safety_calibration
                 SOURCES tst_safety_calibration.cpp ${PROJECT_SOURCE_DIR}/tests/support/FaultyCamera.cpp
                         ${PROJECT_SOURCE_DIR}/tests/support/FaultyCamera.h
                 LIBS ui LABELS gui NEEDS_APP TIMEOUT 300)
