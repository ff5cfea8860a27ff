# The SDL2 gamepad of the Teach mode: the pure axis mapping, a Gamepad with no device present, and
# hot-plug through SDL's virtual joystick (no hardware needed).
retrace_add_test(tst_gamepad_mapping SOURCES tst_gamepad_mapping.cpp LIBS ui LABELS unit)
retrace_add_test(tst_gamepad_none SOURCES tst_gamepad_none.cpp LIBS ui LABELS unit)
retrace_add_test(tst_gamepad_hotplug SOURCES tst_gamepad_hotplug.cpp LIBS ui SDL2::SDL2 LABELS unit)
retrace_add_test(tst_gamepad_settings_dialog SOURCES tst_gamepad_settings_dialog.cpp LIBS ui
                 LABELS gui)
