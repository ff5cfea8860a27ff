retrace_add_test(tst_cli SOURCES tst_cli.cpp LABELS integration NEEDS_APP)
retrace_add_test(tst_experiments SOURCES tst_experiments.cpp LIBS core LABELS integration slow
                 TIMEOUT 3000 NEEDS_APP)
