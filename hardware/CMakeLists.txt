# hardware: every source of frames and every actuator, the simulator (hardware/sim) included.
# Every file, one per line, sorted, grouped by subfolder (the top-level retrace_check_source_lists
# names a file that is in no list).
set(RETRACE_HARDWARE_SOURCES
  Camera.cpp
  Camera.h
  HardwareRig.cpp
  HardwareRig.h
  Logging.cpp
  Logging.h
  RigFactory.cpp
  RigFactory.h
  Robot.cpp
  Robot.h
  RobotFactory.cpp
  RobotFactory.h

  camera/CameraFactory.cpp
  camera/CameraFactory.h
  camera/CameraWatchdog.cpp
  camera/CameraWatchdog.h
  camera/DeviceCamera.cpp
  camera/DeviceCamera.h
  camera/ImageSequenceCamera.cpp
  camera/ImageSequenceCamera.h
  camera/LatestFrameGrabber.cpp
  camera/LatestFrameGrabber.h
  camera/StreamCamera.cpp
  camera/StreamCamera.h
  camera/VideoFileCamera.cpp
  camera/VideoFileCamera.h

  serial/ArduinoDialect.cpp
  serial/ArduinoDialect.h
  serial/ArduinoProtocol.cpp
  serial/ArduinoProtocol.h
  serial/Create2Dialect.cpp
  serial/Create2Dialect.h
  serial/Create2Protocol.cpp
  serial/Create2Protocol.h
  serial/KobukiDialect.cpp
  serial/KobukiDialect.h
  serial/KobukiProtocol.cpp
  serial/KobukiProtocol.h
  serial/SerialDialect.cpp
  serial/SerialDialect.h
  serial/SerialFrameParser.cpp
  serial/SerialFrameParser.h
  serial/SerialPorts.cpp
  serial/SerialPorts.h
  serial/SerialRobot.cpp
  serial/SerialRobot.h
  serial/SerialRobotState.cpp
  serial/SerialRobotWorker.cpp
  serial/SerialRobotWorker.h
  serial/WheelTravelFilter.cpp
  serial/WheelTravelFilter.h

  serial/emulators/ArduinoEmulator.cpp
  serial/emulators/ArduinoEmulator.h
  serial/emulators/Create2Emulator.cpp
  serial/emulators/Create2Emulator.h
  serial/emulators/FirmwareEmulator.cpp
  serial/emulators/FirmwareEmulator.h
  serial/emulators/KobukiEmulator.cpp
  serial/emulators/KobukiEmulator.h
  serial/emulators/MakeFirmwareEmulator.cpp

  sim/Collision.cpp
  sim/Collision.h
  sim/GeneratorGeometry.h
  sim/Kinematics.cpp
  sim/Kinematics.h
  sim/MapGeometry.cpp
  sim/MapGeometry.h
  sim/MvhTeachRun.cpp
  sim/MvhTeachRun.h
  sim/QvnTeachRun.cpp
  sim/QvnTeachRun.h
  sim/Renderer.cpp
  sim/Renderer.h
  sim/RendererImpl.h
  sim/RendererPainting.cpp
  sim/RendererRays.cpp
  sim/ScriptedOperator.cpp
  sim/ScriptedOperator.h
  sim/SensorModel.cpp
  sim/SensorModel.h
  sim/SimCamera.cpp
  sim/SimCamera.h
  sim/SimReplayRun.cpp
  sim/SimReplayRun.h
  sim/SimRobot.cpp
  sim/SimRobot.h
  sim/SimRobotLink.cpp
  sim/SimRobotLink.h
  sim/SimTiming.h
  sim/SimulatedRig.cpp
  sim/SimulatedRig.h
  sim/Simulation.cpp
  sim/Simulation.h
  sim/TextureBank.cpp
  sim/TextureBank.h
  sim/TextureDrawing.cpp
  sim/TextureDrawing.h
  sim/TextureGenerator.cpp
  sim/TextureGenerator.h
  sim/World.cpp
  sim/World.h
  sim/WorldConditions.cpp
  sim/WorldGenerator.cpp
  sim/WorldGenerator.h
  sim/WorldLimits.cpp
  sim/WorldLimits.h
  sim/WorldLoader.cpp
  sim/WorldLoader.h
  sim/WorldMap.cpp
  sim/WorldMap.h
  sim/WorldReader.cpp
  sim/WorldReader.h
  sim/WorldTextureReader.cpp
  sim/WorldTitle.cpp
  sim/WorldTitle.h
  sim/WorldWriter.cpp
)
add_library(hardware STATIC ${RETRACE_HARDWARE_SOURCES})
# The simulator's per-pixel painting and sensor model are the suite's hottest loops (under ASan a
# third of a teaching run's time went to them, mostly the sanitizer's checks of texel reads that
# are masked to the texture's size). They are compiled without the sanitizers so that the
# sanitized suite fits its time budget; everything that calls them stays instrumented, and
# tst_render_realism and the replay tests still check what they paint.
if(RETRACE_SANITIZE MATCHES "address")
  set_source_files_properties(sim/RendererPainting.cpp sim/SensorModel.cpp
    PROPERTIES COMPILE_OPTIONS "-fno-sanitize=address,undefined")
endif()
retrace_layer_include_root(hardware PUBLIC hardware)  # and core's, through the link below
target_link_libraries(hardware
  PUBLIC core Qt6::Core opencv_core
  PRIVATE Qt6::SerialPort opencv_imgproc opencv_imgcodecs opencv_videoio)

# The built-in worlds (builtin:NAME), embedded as Qt resources under :/worlds. A glob: every file
# in resources/worlds is a built-in world by definition, and there is no other list to forget.
file(GLOB RETRACE_BUILTIN_WORLDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/worlds/*.json)
qt_add_resources(hardware retrace_worlds
  PREFIX /worlds
  BASE ${PROJECT_SOURCE_DIR}/resources/worlds
  FILES ${RETRACE_BUILTIN_WORLDS})
