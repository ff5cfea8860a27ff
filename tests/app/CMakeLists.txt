retrace_add_test(tst_cli SOURCES tst_cli.cpp LABELS integration NEEDS_APP)
retrace_add_test(tst_experiments SOURCES tst_experiments.cpp LIBS core LABELS integration slow
                 TIMEOUT 3000 NEEDS_APP
                 USES_ROUTES office-u office-u-qvn
                 CASES fig6 "fig6IsIdenticalWhateverTheJobs fig6FieldHasItsMinimumAtTheWaypoint"
                       table2 reducedTable2
                       table3 "table3OneSpeedPerMethodHasCompleteOutput refusesAMethodTheRouteWasNotTaughtFor")
# Qt Test's own limit per test function (300 s by default) is too short for the reduced tables.
set_property(TEST ${RETRACE_LAST_TESTS} APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=2900000)
# Issue 17's unseen worlds, reduced: one generated building, taught, replayed and replayed again
# under changed conditions.
retrace_add_test(tst_unseen_worlds SOURCES tst_unseen_worlds.cpp LIBS core LABELS integration slow
                 TIMEOUT 1800 NEEDS_APP)
set_property(TEST tst_unseen_worlds APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=1700000)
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
                 LABELS integration gui slow TIMEOUT 1800 NEEDS_APP
                 USES_ARENA_ROUTE USES_ROUTES arena-qvn office-u office-u-qvn
                 CASES arena-mvh sameReportBothWays:homing-arena-mvh
                       arena-qvn sameReportBothWays:homing-arena-qvn
                       office-u-mvh sameReportBothWays:office-u-mvh
                       office-u-qvn sameReportBothWays:office-u-qvn)
set_property(TEST ${RETRACE_LAST_TESTS} APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=1700000)

# `retrace match` as a user meets it: text and JSON, the picture, the refusals.
retrace_add_test(tst_match_command SOURCES tst_match_command.cpp
                 LIBS core LABELS integration NEEDS_APP)
# Real photographs with known motion (opencv-doc's stereo pairs, ground truth from this test's
# stereo calibration): issue 16.
retrace_add_test(tst_match_real_pairs SOURCES tst_match_real_pairs.cpp
                 LIBS core LABELS integration NEEDS_APP)
# The JSON reproducers of issue 14 (tests/data/reproducers/*-json, also the fuzz corpus seeds)
# through `route check` and `world check`.
retrace_add_test(tst_json_reproducers SOURCES tst_json_reproducers.cpp
                 LIBS opencv_core opencv_imgcodecs LABELS integration NEEDS_APP)
# Crafted input files (issue 14) through the subcommands that read them.
retrace_add_test(tst_input_cli
                 SOURCES tst_input_cli.cpp ${PROJECT_SOURCE_DIR}/tests/support/InputReproducers.h
                         ${PROJECT_SOURCE_DIR}/tests/support/SyntheticRoutes.h
                 LIBS core opencv_core ZLIB::ZLIB LABELS integration NEEDS_APP)
# `retrace route check|info`, and `route check` refusing the QVN routes that replay refuses.
retrace_add_test(tst_route_cli
                 SOURCES tst_route_cli.cpp ${PROJECT_SOURCE_DIR}/tests/support/SyntheticRoutes.h
                 LIBS core opencv_core LABELS integration NEEDS_APP)
retrace_add_test(tst_route_qvn_check
                 SOURCES tst_route_qvn_check.cpp
                         ${PROJECT_SOURCE_DIR}/tests/support/SyntheticRoutes.h
                 LIBS core opencv_core LABELS integration NEEDS_APP)
# `retrace replay --record` on the homing arena, then `retrace replay-offline` on the dataset.
retrace_add_test(tst_recorded_replay SOURCES tst_recorded_replay.cpp
                 LIBS hardware LABELS integration NEEDS_APP TIMEOUT 600 USES_ARENA_ROUTE)
# Two runs of the executable in one test function: room for the sanitizers.
set_property(TEST tst_recorded_replay APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=580000)
# retrace bench homing (app/commands/HomingBenchmark) from the command line.
retrace_add_test(tst_bench_homing_cli SOURCES tst_bench_homing_cli.cpp
                 LIBS Qt6::Core LABELS integration NEEDS_APP)
# `retrace render` and `retrace bench render` (the simulated camera).
retrace_add_test(tst_render_cli SOURCES tst_render_cli.cpp
                 LIBS opencv_core opencv_imgcodecs LABELS integration NEEDS_APP)
# `retrace world`.
retrace_add_test(tst_world_cli SOURCES tst_world_cli.cpp
                 LIBS hardware opencv_imgcodecs LABELS integration NEEDS_APP)
# The window ended by each termination signal while a replay drives a serial robot on a pty.
retrace_add_test(tst_gui_signals SOURCES tst_gui_signals.cpp LIBS hardware LABELS gui integration
                 NEEDS_APP TIMEOUT 900)
