retrace_add_test(tst_cli SOURCES tst_cli.cpp LABELS integration NEEDS_APP)
retrace_add_test(tst_experiments SOURCES tst_experiments.cpp LIBS core LABELS integration slow
                 TIMEOUT 3000 NEEDS_APP)
# Qt Test's own limit per test function (300 s by default) is too short for the reduced tables.
set_property(TEST tst_experiments APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=2900000)
# `retrace drive` ended by each termination signal while it drives an emulated robot on a pty.
retrace_add_test(tst_drive_signals SOURCES tst_drive_signals.cpp LIBS hardware LABELS integration
                 NEEDS_APP TIMEOUT 600)
# Bad arguments and inputs of every subcommand: refused with exit 2, never an abort (issue 14).
retrace_add_test(tst_cli_bad_input SOURCES tst_cli_bad_input.cpp LIBS opencv_core opencv_imgcodecs
                 LABELS integration NEEDS_APP)
# Every exception a subcommand lets escape is one line and exit 1 (issue 14, item 7).
retrace_add_test(tst_command_guard
                 SOURCES tst_command_guard.cpp ${PROJECT_SOURCE_DIR}/app/CommandGuard.cpp
                         ${PROJECT_SOURCE_DIR}/app/Command.cpp
                 LIBS core opencv_core LABELS unit)
# The window's replay and `retrace replay` give the same report (issue 15: one ReplayRun).
retrace_add_test(tst_gui_replay_equals_cli SOURCES tst_gui_replay_equals_cli.cpp LIBS core
                 LABELS integration gui slow TIMEOUT 1800 NEEDS_APP)
set_property(TEST tst_gui_replay_equals_cli APPEND PROPERTY ENVIRONMENT
             QTEST_FUNCTION_TIMEOUT=1700000)
