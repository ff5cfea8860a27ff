retrace_add_test(tst_dataset_roundtrip SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_dataset_roundtrip.cpp
                 LIBS core LABELS unit)
# Teaches a route, replays three waypoints live and offline: minutes under the sanitizers.
retrace_add_test(tst_recorded_replay SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_recorded_replay.cpp
                 LIBS hardware LABELS integration slow NEEDS_APP)
set_property(TEST tst_recorded_replay APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=880000)
