retrace_add_test(tst_reference_selector SOURCES tst_reference_selector.cpp LIBS core LABELS unit)
