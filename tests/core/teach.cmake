retrace_add_test(tst_reference_selector
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_reference_selector.cpp LIBS core LABELS unit)
