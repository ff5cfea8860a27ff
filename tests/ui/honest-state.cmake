# Issue 13, honest state and plots: the Connect dialog refuses what cannot work and the status bar
# shows what is connected; calibration from an image folder; the telemetry plots and the map.
retrace_add_test(tst_safety_connection SOURCES tst_safety_connection.cpp LIBS ui LABELS gui
                 TIMEOUT 300)
retrace_add_test(tst_safety_calibration SOURCES tst_safety_calibration.cpp LIBS ui LABELS gui
                 NEEDS_APP TIMEOUT 300)
retrace_add_test(tst_telemetry_plots SOURCES tst_telemetry_plots.cpp LIBS ui Qt6::Charts
                 LABELS gui)
