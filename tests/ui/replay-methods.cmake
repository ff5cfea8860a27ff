# The Replay mode with every method: the method list, the refusal of a route that does not suit
# the method, and a QVN replay through the widget with its plots.
retrace_add_test(tst_replay_mode_methods SOURCES tst_replay_mode_methods.cpp LIBS ui Qt6::Charts
                 LABELS gui integration TIMEOUT 300 USES_ARENA_ROUTE)
retrace_add_test(tst_replay_hardware SOURCES tst_replay_hardware.cpp LIBS ui LABELS integration
                 USES_ARENA_ROUTE)
