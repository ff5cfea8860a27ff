# The controllers (ui/controllers) driven in simulated time, and their rig on real hardware (a
# serial robot emulated on a pty, an image-folder camera).
retrace_add_test(tst_teach_controller SOURCES tst_teach_controller.cpp ControllerStepping.h
                 LIBS ui LABELS integration gui TIMEOUT 300)
retrace_add_test(tst_replay_controller SOURCES tst_replay_controller.cpp ControllerStepping.h
                 LIBS ui LABELS integration gui TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_replay_hardware SOURCES tst_replay_hardware.cpp LIBS ui LABELS integration
                 USES_ARENA_ROUTE)
retrace_add_test(tst_hardware_rig SOURCES tst_hardware_rig.cpp LIBS ui LABELS integration)
