retrace_add_test(tst_language SOURCES tst_language.cpp LIBS ui LABELS unit)
retrace_add_test(tst_calibration_wizard SOURCES tst_calibration_wizard.cpp LIBS ui LABELS gui)
