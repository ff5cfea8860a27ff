# The controllers' rig on real hardware (a serial robot emulated on a pty, an image-folder camera).
retrace_add_test(tst_hardware_rig SOURCES tst_hardware_rig.cpp LIBS ui LABELS integration)
# A past replay's report and telemetry opened again in the replay viewer.
retrace_add_test(tst_past_replay SOURCES tst_past_replay.cpp LIBS ui LABELS gui)
