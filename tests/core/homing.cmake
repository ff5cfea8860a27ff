retrace_add_test(tst_local_minimum SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_local_minimum.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_mvh_state_machine SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_mvh_state_machine.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_replay_output SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_replay_output.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_qvn_funnel_lane SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_qvn_funnel_lane.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_evh_control SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_evh_control.cpp
                 LIBS core LABELS unit)
# telemetry.csv on a full disk (/dev/full behind a link): "disk full", no partial file.
retrace_add_test(tst_telemetry_disk_full SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_telemetry_disk_full.cpp
                 LIBS core LABELS unit)
