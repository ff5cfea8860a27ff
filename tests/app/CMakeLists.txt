retrace_add_test(tst_cli SOURCES tst_cli.cpp LABELS integration NEEDS_APP)
