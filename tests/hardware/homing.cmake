retrace_add_test(tst_sim_local_homing
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_local_homing.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900)
retrace_add_test(tst_sim_route_replay
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_route_replay.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 1200)
