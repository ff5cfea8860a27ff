# app: the retrace executable, a thin main() plus the command line.
# Every file, one per line, sorted, grouped by subfolder (the top-level retrace_check_source_lists
# names a file that is in no list).
set(RETRACE_APP_SOURCES
  Arguments.cpp
  Arguments.h
  Command.cpp
  Command.h
  CommandGuard.cpp
  CommandGuard.h
  CommandLine.cpp
  CommandLine.h
  TerminationSignals.cpp
  TerminationSignals.h
  main.cpp

  commands/BenchCommand.cpp
  commands/Benchmark.cpp
  commands/Benchmark.h
  commands/CalibrateCommand.cpp
  commands/DriveCommand.cpp
  commands/EmulateCommand.cpp
  commands/ExperimentCommand.cpp
  commands/GuiCommand.cpp
  commands/HomingBenchmark.cpp
  commands/HomingBenchmark.h
  commands/MatchCommand.cpp
  commands/PortsCommand.cpp
  commands/RenderCommand.cpp
  commands/ReplayCommand.cpp
  commands/ReplayOfflineCommand.cpp
  commands/RouteCheckBenchmark.cpp
  commands/RouteCheckBenchmark.h
  commands/RouteCommand.cpp
  commands/TeachCommand.cpp
  commands/WorldCommand.cpp

  experiments/Experiments.cpp
  experiments/Experiments.h
  experiments/Fig6Experiment.cpp
  experiments/Plot.cpp
  experiments/Plot.h
  experiments/StartOffset.cpp
  experiments/StartOffset.h
  experiments/Table1Experiment.cpp
  experiments/Table2Experiment.cpp
  experiments/Table3Experiment.cpp
  experiments/TrialPool.cpp
  experiments/TrialPool.h
  experiments/UnseenExperiment.cpp
)
qt_add_executable(retrace ${RETRACE_APP_SOURCES})
retrace_layer_include_root(retrace PRIVATE app)  # and every library's, through the links below
target_link_libraries(retrace PRIVATE ui hardware core Qt6::Core Qt6::Gui Qt6::Widgets)
target_compile_definitions(retrace PRIVATE RETRACE_VERSION="${PROJECT_VERSION}")
set_target_properties(retrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
