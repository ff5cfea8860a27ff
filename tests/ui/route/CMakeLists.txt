# The Route mode: the route document with undo, the route checks, and the mode's widget.
retrace_add_test(tst_route_document SOURCES tst_route_document.cpp LIBS ui LABELS unit)
retrace_add_test(tst_route_checks SOURCES tst_route_checks.cpp LIBS ui LABELS unit TIMEOUT 300)
retrace_add_test(tst_route_mode_widget SOURCES tst_route_mode_widget.cpp LIBS ui LABELS gui unit)
