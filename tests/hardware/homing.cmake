retrace_add_test(tst_sim_local_homing
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_local_homing.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900)
retrace_add_test(tst_sim_route_replay
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_route_replay.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900)
# One Qt Test function runs every trial (a whole route): beyond Qt Test's 300 s default under the
# sanitizers, where a replay of hall-rectangle alone takes about 4 minutes
# (RETRACE_ROUTE_REPLAY_WORLDS=all adds the hallways: run that one with --timeout 2400).
set_property(TEST tst_sim_local_homing APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=880000)
set_property(TEST tst_sim_route_replay APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=2390000)
