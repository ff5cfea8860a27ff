retrace_add_test(tst_dataset_roundtrip SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_dataset_roundtrip.cpp
                 LIBS core LABELS unit)
# `retrace replay --record` on the homing arena, then `retrace replay-offline` on the dataset.
retrace_add_test(tst_recorded_replay SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_recorded_replay.cpp
                 LIBS hardware LABELS integration NEEDS_APP TIMEOUT 600 USES_ARENA_ROUTE)
# Two runs of the executable in one test function: room for the sanitizers.
set_property(TEST tst_recorded_replay APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=580000)
