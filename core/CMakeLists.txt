# core: the vision and homing logic. std, OpenCV, Eigen and Qt Core only (see RetraceLayering).
# Every file, one per line, sorted, grouped by subfolder (the top-level retrace_check_source_lists
# names a file that is in no list).
set(RETRACE_CORE_SOURCES
  AtomicFile.cpp
  AtomicFile.h
  CameraModel.cpp
  CameraModel.h
  CameraMountText.cpp
  CameraMountText.h
  Clock.cpp
  Clock.h
  Elide.cpp
  Elide.h
  FileStorageText.cpp
  FileStorageText.h
  InputFile.cpp
  InputFile.h
  JsonFieldReader.cpp
  JsonFieldReader.h
  Logging.cpp
  Logging.h
  NaturalSort.cpp
  NaturalSort.h
  Pose.cpp
  Pose.h
  StrictJson.cpp
  StrictJson.h
  Twist.h
  WriteFailure.cpp
  WriteFailure.h

  baselines/BaselineParameterTables.cpp
  baselines/EvhController.cpp
  baselines/EvhController.h
  baselines/EvhParameters.h
  baselines/EvhReplayMethod.cpp
  baselines/EvhReplayMethod.h
  baselines/ParameterTable.h
  baselines/QvnFunnelLane.cpp
  baselines/QvnFunnelLane.h
  baselines/QvnMilestones.cpp
  baselines/QvnMilestones.h
  baselines/QvnParameters.h
  baselines/QvnReplayMethod.cpp
  baselines/QvnReplayMethod.h
  baselines/QvnTeacher.cpp
  baselines/QvnTeacher.h

  calibration/CalibrationCoverage.cpp
  calibration/CalibrationCoverage.h
  calibration/CalibrationQuality.cpp
  calibration/CalibrationQuality.h
  calibration/ChessboardCalibration.cpp
  calibration/ChessboardCalibration.h
  calibration/ChessboardDetection.cpp
  calibration/ChessboardDetection.h

  dataset/Dataset.cpp
  dataset/Dataset.h
  dataset/DatasetJson.cpp
  dataset/DatasetJson.h
  dataset/DatasetRecorder.cpp
  dataset/DatasetRecorder.h

  homing/CachedReferences.cpp
  homing/CachedReferences.h
  homing/LocalMinimumDetector.cpp
  homing/LocalMinimumDetector.h
  homing/MvhEngine.cpp
  homing/MvhEngine.h
  homing/MvhParameterTable.cpp
  homing/MvhParameterTable.h
  homing/MvhParameters.h
  homing/MvhReplayMethod.cpp
  homing/MvhReplayMethod.h
  homing/MvhSearch.cpp
  homing/MvhStateMachine.cpp
  homing/MvhStateMachine.h
  homing/MvhStepMath.h
  homing/MvhTaughtOdometry.cpp
  homing/ReplayMethod.h
  homing/ReplayReport.cpp
  homing/ReplayReport.h
  homing/Telemetry.cpp
  homing/Telemetry.h
  homing/TelemetryCsv.cpp
  homing/TelemetryCsv.h
  homing/YawTracker.cpp
  homing/YawTracker.h

  route/CameraMatch.cpp
  route/CameraMatch.h
  route/FeatureCache.cpp
  route/FeatureCache.h
  route/FileSystem.cpp
  route/FileSystem.h
  route/Route.cpp
  route/Route.h
  route/RouteError.h
  route/RouteFolder.cpp
  route/RouteFolder.h
  route/RouteJournal.cpp
  route/RouteJournal.h
  route/RouteJson.cpp
  route/RouteJson.h
  route/RouteStorage.cpp
  route/RouteStorage.h
  route/RouteStorageSave.cpp
  route/RouteValidation.cpp
  route/RouteValidation.h

  run/CameraPort.h
  run/ReplayMethods.cpp
  run/ReplayMethods.h
  run/ReplayRun.cpp
  run/ReplayRun.h
  run/Rig.cpp
  run/Rig.h
  run/RobotPort.h
  run/StepTiming.h
  run/TeachRun.cpp
  run/TeachRun.h

  teach/ReferenceSelector.cpp
  teach/ReferenceSelector.h
  teach/TeachMountEstimator.cpp
  teach/TeachMountEstimator.h
  teach/TeachSession.cpp
  teach/ViewWarnings.cpp
  teach/ViewWarnings.h
  teach/TeachSession.h

  vision/CameraFile.cpp
  vision/CameraFile.h
  vision/CameraGeometry.cpp
  vision/CameraGeometry.h
  vision/EssentialRefinement.cpp
  vision/EssentialRefinement.h
  vision/FeatureExtractor.cpp
  vision/FeatureExtractor.h
  vision/FeatureMatcher.cpp
  vision/FeatureMatcher.h
  vision/Features.cpp
  vision/Features.h
  vision/GeneralEstimate.cpp
  vision/GeneralEstimate.h
  vision/GuidedMatching.cpp
  vision/GuidedMatching.h
  vision/ImageDecoder.cpp
  vision/ImageDecoder.h
  vision/ImageFile.cpp
  vision/ImageFile.h
  vision/MatBufferPool.cpp
  vision/MatBufferPool.h
  vision/MatchDrawing.cpp
  vision/MatchDrawing.h
  vision/MotionEstimate.h
  vision/MotionEstimator.cpp
  vision/MotionEstimator.h
  vision/MotionMeasures.cpp
  vision/MotionMeasures.h
  vision/MountEstimation.cpp
  vision/MountEstimation.h
  vision/PaperCamera.cpp
  vision/PaperCamera.h
  vision/PlanarEstimate.cpp
  vision/PlanarEstimate.h
  vision/PlanarMotion.cpp
  vision/PlanarMotion.h
  vision/ReferenceFeatures.cpp
  vision/ReferenceFeatures.h
)
add_library(core STATIC ${RETRACE_CORE_SOURCES})
retrace_layer_include_root(core PUBLIC core)  # "core/..." and nothing else (RetraceLayering)
find_package(ZLIB REQUIRED)  # feature cache stamps (FeatureCache.cpp); OpenCV links it anyway
target_link_libraries(core
  PUBLIC Qt6::Core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_calib3d opencv_video
          Eigen3::Eigen ZLIB::ZLIB)
# Headers of core that expose cv:: types include OpenCV themselves; consumers need its include path.
target_include_directories(core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
