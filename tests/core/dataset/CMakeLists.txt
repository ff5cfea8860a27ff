retrace_add_test(tst_dataset_roundtrip SOURCES tst_dataset_roundtrip.cpp LIBS core LABELS unit)
