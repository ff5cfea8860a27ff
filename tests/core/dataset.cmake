retrace_add_test(tst_dataset_roundtrip SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_dataset_roundtrip.cpp
                 LIBS core LABELS unit)
