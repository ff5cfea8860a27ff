# The operator's safety in the window (issue 13): the emergency stop from every widget, the
# refusals while it is latched, one run per Start, one driver at a time, the safety log, and the
# refusals that must be dialogs. Each drives the real widgets offscreen in simulated time.
retrace_add_test(tst_safety_stop SOURCES tst_safety_stop.cpp SafetyTestSupport.h
                 LIBS ui LABELS gui integration TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_safety_start SOURCES tst_safety_start.cpp SafetyTestSupport.h
                 LIBS ui LABELS gui integration TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_safety_teach SOURCES tst_safety_teach.cpp SafetyTestSupport.h
                 LIBS ui LABELS gui integration TIMEOUT 600)
retrace_add_test(tst_safety_messages SOURCES tst_safety_messages.cpp SafetyTestSupport.h
                 LIBS ui LABELS gui integration TIMEOUT 300)
