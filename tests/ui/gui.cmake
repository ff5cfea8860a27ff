# The operator's application: controllers driven in simulated time, and the window rendered
# offscreen by `retrace gui --screenshot`.
retrace_add_test(tst_teach_controller SOURCES tst_teach_controller.cpp ControllerTestSupport.h
                 LIBS ui LABELS integration gui TIMEOUT 300)
retrace_add_test(tst_replay_controller SOURCES tst_replay_controller.cpp ControllerTestSupport.h
                 LIBS ui LABELS integration gui TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_gui_screenshot SOURCES tst_gui_screenshot.cpp LIBS Qt6::Gui LABELS gui integration
                 NEEDS_APP TIMEOUT 600)
