# retrace bench homing (app/commands/HomingBenchmark) from the command line.
retrace_add_test(tst_bench_homing_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_bench_homing_cli.cpp
                 LIBS Qt6::Core LABELS integration NEEDS_APP)
