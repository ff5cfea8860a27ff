# The strict JSON reader of every Retrace file.
retrace_add_test(tst_strict_json SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_strict_json.cpp
                 LIBS core LABELS unit)
