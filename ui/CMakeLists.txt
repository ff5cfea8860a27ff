# ui: widgets, models, and the controllers that wire them to the hardware and core workers.
# Every file, one per line, sorted, grouped by subfolder (the top-level retrace_check_source_lists
# names a file that is in no list).
set(RETRACE_UI_SOURCES
  ConnectionDialog.cpp
  ConnectionDialog.h
  EventLoopStallMeter.cpp
  EventLoopStallMeter.h
  ImageConversion.cpp
  ImageConversion.h
  Language.cpp
  Language.h
  Logging.cpp
  Logging.h
  MainWindow.cpp
  MainWindow.h
  MainWindowMenus.cpp
  MainWindowRouteFiles.cpp
  RefusalBox.cpp
  RefusalBox.h
  SafetySupervisor.cpp
  SafetySupervisor.h
  ScreenshotTour.cpp
  ScreenshotTour.h
  StatusPanel.cpp
  StatusPanel.h

  calibration/CalibrationCapturePage.cpp
  calibration/CalibrationCapturePage.h
  calibration/CalibrationLauncher.cpp
  calibration/CalibrationLauncher.h
  calibration/CalibrationResultPage.cpp
  calibration/CalibrationResultPage.h
  calibration/CalibrationWizard.cpp
  calibration/CalibrationWizard.h
  calibration/CoverageMapView.cpp
  calibration/CoverageMapView.h

  controllers/DemoRouteBuilder.cpp
  controllers/DemoRouteBuilder.h
  controllers/ReplayController.cpp
  controllers/ReplayController.h
  controllers/ReplayWorker.cpp
  controllers/ReplayWorker.h
  controllers/RigTypes.cpp
  controllers/RigTypes.h
  controllers/RigWorker.cpp
  controllers/RigWorker.h
  controllers/TeachController.cpp
  controllers/TeachController.h
  controllers/TeachWorker.cpp
  controllers/TeachWorker.h
  controllers/WorkerThread.cpp
  controllers/WorkerThread.h

  input/Gamepad.cpp
  input/Gamepad.h
  input/GamepadMapping.cpp
  input/GamepadMapping.h
  input/GamepadSettingsDialog.cpp
  input/GamepadSettingsDialog.h

  route/RetakeSource.cpp
  route/RetakeSource.h
  route/RouteCheckRunner.cpp
  route/RouteCheckRunner.h
  route/RouteChecks.cpp
  route/RouteChecks.h
  route/RouteDocument.cpp
  route/RouteDocument.h
  route/RouteEditCommands.cpp
  route/RouteEditCommands.h
  route/RouteModeWidget.cpp
  route/RouteModeWidget.h
  route/RoutePrompts.cpp
  route/RoutePrompts.h
  route/WaypointList.cpp
  route/WaypointList.h

  widgets/ImageView.cpp
  widgets/ImageView.h
  widgets/JoystickPad.cpp
  widgets/JoystickPad.h
  widgets/PastReplayDialog.cpp
  widgets/PastReplayDialog.h
  widgets/PlotScale.cpp
  widgets/PlotScale.h
  widgets/ReplayModeWidget.cpp
  widgets/ReplayModeWidget.h
  widgets/ReplaySummary.cpp
  widgets/ReplaySummary.h
  widgets/RingBuffer.h
  widgets/SegmentedLineSeries.cpp
  widgets/SegmentedLineSeries.h
  widgets/SimMapView.cpp
  widgets/SimMapView.h
  widgets/SpeedSpinBox.cpp
  widgets/SpeedSpinBox.h
  widgets/TeachModeWidget.cpp
  widgets/TeachModeWidget.h
  widgets/TelemetryPlots.cpp
  widgets/TelemetryPlots.h
)
add_library(ui STATIC ${RETRACE_UI_SOURCES})
retrace_layer_include_root(ui PUBLIC ui)  # and hardware's and core's, through the links below
target_link_libraries(ui
  PUBLIC hardware core Qt6::Core Qt6::Gui Qt6::Widgets
  PRIVATE Qt6::Charts SDL2::SDL2 opencv_core opencv_imgproc)

# Translations of every user-visible string in the project, embedded in ui under :/i18n. The .qm
# files are built here; the update_translations target (lupdate over the source lists of core,
# hardware, ui and the executable) is set up in the top-level CMakeLists.txt, after app/.
set(RETRACE_TS_FILES ${PROJECT_SOURCE_DIR}/translations/retrace_de.ts
                     ${PROJECT_SOURCE_DIR}/translations/retrace_zh_TW.ts)
set(RETRACE_TS_FILES ${RETRACE_TS_FILES} PARENT_SCOPE)
qt_add_lrelease(ui TS_FILES ${RETRACE_TS_FILES} QM_FILES_OUTPUT_VARIABLE RETRACE_QM_FILES)
qt_add_resources(ui ui_translations
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${RETRACE_QM_FILES})
