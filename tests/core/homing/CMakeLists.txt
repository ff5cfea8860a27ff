retrace_add_test(tst_local_minimum SOURCES tst_local_minimum.cpp LIBS core LABELS unit)
retrace_add_test(tst_mvh_state_machine SOURCES tst_mvh_state_machine.cpp LIBS core LABELS unit)
retrace_add_test(tst_replay_output SOURCES tst_replay_output.cpp LIBS core LABELS unit)
# telemetry.csv on a full disk (/dev/full behind a link): "disk full", no partial file.
retrace_add_test(tst_telemetry_disk_full SOURCES tst_telemetry_disk_full.cpp LIBS core LABELS unit)
retrace_add_test(tst_yaw_tracker SOURCES tst_yaw_tracker.cpp LIBS core LABELS unit)
