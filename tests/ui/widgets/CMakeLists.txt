# The widgets (ui/widgets): the Replay mode with every method (the method list, the refusal of a
# route that does not suit the method, a QVN replay with its plots), a past replay's report and
# telemetry opened again in the replay viewer, the telemetry plots and the map.
retrace_add_test(tst_replay_mode_methods SOURCES tst_replay_mode_methods.cpp LIBS ui Qt6::Charts
                 LABELS gui integration TIMEOUT 300 USES_ARENA_ROUTE)
retrace_add_test(tst_past_replay SOURCES tst_past_replay.cpp LIBS ui LABELS gui)
retrace_add_test(tst_telemetry_plots SOURCES tst_telemetry_plots.cpp LIBS ui Qt6::Charts
                 LABELS gui)
