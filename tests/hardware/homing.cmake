retrace_add_test(tst_sim_local_homing
                 SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_local_homing.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900)
