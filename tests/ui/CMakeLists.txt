# Tests of ui/, one folder per folder of ui/ (the files at ui/'s top level: here).

retrace_add_test(tst_language SOURCES tst_language.cpp LIBS ui LABELS unit)
# The main window with a route open: its title, undo, and closing with unsaved edits.
retrace_add_test(tst_route_main_window SOURCES tst_route_main_window.cpp LIBS ui LABELS gui)
# The window of `retrace gui --screenshot` rendered offscreen in-process (ui/ScreenshotTour).
retrace_add_test(tst_gui_screenshot SOURCES tst_gui_screenshot.cpp LIBS ui LABELS gui integration
                 TIMEOUT 600)
# Issue 13, honest state: the Connect dialog refuses what cannot work and the status bar shows
# what is connected.
retrace_add_test(tst_safety_connection SOURCES tst_safety_connection.cpp LIBS ui LABELS gui
                 TIMEOUT 300)
# The operator's safety in the window (issue 13): the emergency stop from every widget, the
# refusals while it is latched, one run per Start, one driver at a time, the safety log, and the
# refusals that must be dialogs. Each drives the real widgets offscreen in simulated time.
retrace_add_test(tst_safety_stop SOURCES tst_safety_stop.cpp MainWindowDriver.h
                 LIBS ui LABELS gui integration TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_safety_start SOURCES tst_safety_start.cpp MainWindowDriver.h
                 LIBS ui LABELS gui integration TIMEOUT 600 USES_ARENA_ROUTE)
retrace_add_test(tst_safety_teach SOURCES tst_safety_teach.cpp MainWindowDriver.h
                 LIBS ui LABELS gui integration TIMEOUT 600)
retrace_add_test(tst_safety_messages SOURCES tst_safety_messages.cpp MainWindowDriver.h
                 LIBS ui LABELS gui integration TIMEOUT 300)

add_subdirectory(calibration)
add_subdirectory(controllers)
add_subdirectory(input)
add_subdirectory(route)
add_subdirectory(widgets)
