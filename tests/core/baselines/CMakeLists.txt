# The baseline methods (core/baselines): EVH's control law and QVN's funnel lane.
retrace_add_test(tst_qvn_funnel_lane SOURCES tst_qvn_funnel_lane.cpp LIBS core LABELS unit)
retrace_add_test(tst_evh_control SOURCES tst_evh_control.cpp LIBS core LABELS unit)
