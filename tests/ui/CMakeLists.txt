retrace_add_test(tst_language SOURCES tst_language.cpp LIBS ui LABELS unit)
