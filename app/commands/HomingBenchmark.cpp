#include "app/commands/HomingBenchmark.h"

#include <QCoreApplication>
#include <algorithm>
#include <chrono>

#include "core/homing/MvhEngine.h"
#include "core/route/Route.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"
#include "hardware/sim/Renderer.h"

namespace retrace::app {

namespace {

using Clock = std::chrono::steady_clock;

/// The reference of a frame: the view this far ahead on the same leg of the route, as the target
/// waypoint of a replay is some way ahead of the robot.
constexpr double kReferenceAhead_m = 0.75;
/// How far the current views stray from the taught line (sideways, and in heading).
constexpr double kLateralOffset_m = 0.15;
constexpr double kHeadingOffset_deg = 8.0;
/// The references were taught this long before the replay: people have moved since.
constexpr double kReplayLater_s = 40.0;
constexpr double kFramePeriod_s = 0.1;
constexpr int kWarmUpSteps = 3;

QString detailName(const char* name) { return QCoreApplication::translate("BenchCommand", name); }

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The frames of one resolution and the images of their references.
struct RenderedViews {
  QString size;
  CameraModel camera;
  std::vector<cv::Mat> frames;
  std::vector<cv::Mat> references;
};

RenderedViews renderViews(const sim::World& world, const std::vector<PosePair>& pairs, int width,
                          int height) {
  sim::RenderOptions options;
  options.width = width;
  options.height = height;
  sim::Renderer renderer(world, options);
  RenderedViews views;
  views.size = QStringLiteral("%1x%2").arg(width).arg(height);
  views.camera = renderer.model();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double t_s = kFramePeriod_s * double(i);
    views.references.push_back(renderer.render(pairs[i].reference, t_s));
    views.frames.push_back(renderer.render(pairs[i].current, t_s + kReplayLater_s));
  }
  return views;
}

/// A one-waypoint route whose target is `reference`: what the homing engine needs besides the
/// cached features (its camera, its feature type, the waypoint's pose).
route::Route oneWaypointRoute(const CameraModel& camera, vision::FeatureType type,
                              const Pose2D& reference) {
  route::Route route;
  route.name = QStringLiteral("bench");
  route.camera = camera;
  route.features = type;
  route::Waypoint waypoint;
  waypoint.kind = route::WaypointKind::Final;
  waypoint.odometry = reference;
  route.waypoints.push_back(waypoint);
  return route;
}

/// What a configuration leaves out, for cost ratios measured in the same run.
enum class Variant {
  Full,
  OneModel,      ///< the planar fit alone, as before model selection (issue 16)
  NoFloorAlias,  ///< without the floor-alias check's fit to the matches above the horizon
  FirstPass,     ///< no guided matching and no second SIFT detection of a poor view
};

BenchRow benchConfiguration(const RenderedViews& views, const std::vector<PosePair>& pairs,
                            vision::FeatureType type, Variant variant = Variant::Full) {
  BenchRow row;
  row.configuration = QStringLiteral("%1-%2").arg(vision::featureTypeName(type), views.size);
  homing::MvhEngineSettings settings;
  settings.vision.features.type = type;
  if (variant == Variant::OneModel) {
    row.configuration += QStringLiteral("-one-model");
    settings.vision.motion.selectModel = false;
  } else if (variant == Variant::NoFloorAlias) {
    row.configuration += QStringLiteral("-no-floor-alias");
    settings.vision.motion.floorAliasCheck = false;
  } else if (variant == Variant::FirstPass) {
    row.configuration += QStringLiteral("-first-pass");
    settings.vision.motion.guidedMatching = false;
    settings.vision.features.siftMinKeypoints = 0;
  }

  // The route's feature cache, as a replay reads it: the references' features, extracted once.
  const auto setupStart = Clock::now();
  vision::MotionEstimator referenceExtractor(views.camera, settings.vision);
  std::vector<vision::ReferenceFeatures> references;
  for (const cv::Mat& image : views.references) {
    references.push_back(referenceExtractor.makeReference(image));
  }
  row.setup_ms = msSince(setupStart);

  // The timed samples: one MvhEngine::step per frame, each against its own reference. A fresh
  // engine per frame (built outside the timer) starts in the search state, which estimates the
  // geometry on every frame.
  BenchDetail matches{detailName(QT_TRANSLATE_NOOP("BenchCommand", "matches")), {}};
  BenchDetail inliers{detailName(QT_TRANSLATE_NOOP("BenchCommand", "inliers")), {}};
  const std::size_t warmUp = std::min<std::size_t>(kWarmUpSteps, views.frames.size());
  for (std::size_t i = 0; i < warmUp + views.frames.size(); ++i) {
    const std::size_t k = i < warmUp ? i : i - warmUp;
    homing::MvhEngine engine(oneWaypointRoute(views.camera, type, pairs[k].reference),
                             {references[k]}, settings);
    const double t_s = kFramePeriod_s * double(k);
    const double cpu0 = threadCpu_ms();
    const auto start = Clock::now();
    const homing::HomingStep step = engine.step(views.frames[k], t_s);
    const double wall_ms = msSince(start);
    const double cpu_ms = threadCpu_ms() - cpu0;
    if (i < warmUp) continue;
    row.samples_ms.push_back(wall_ms);
    row.cpu_ms.push_back(cpu_ms);
    matches.values.push_back(step.record.matches);
    inliers.values.push_back(step.record.inliers);
  }

  // A second pass through the same pipeline by its parts (as MotionEstimator::estimate and
  // MvhEngine::step run them), to show where the time goes: CPU time of the thread, which a
  // loaded machine inflates less than the wall clock. The geometry stage is the whole of
  // matchAndEstimate() (with guided matching: a second match among the admitted pairs and a
  // second fit) less the first match, timed alone before it.
  BenchDetail extractStage{detailName(QT_TRANSLATE_NOOP("BenchCommand", "extract_cpu_ms")), {}};
  BenchDetail matchStage{detailName(QT_TRANSLATE_NOOP("BenchCommand", "match_cpu_ms")), {}};
  BenchDetail geometryStage{detailName(QT_TRANSLATE_NOOP("BenchCommand", "geometry_cpu_ms")), {}};
  BenchDetail decideStage{detailName(QT_TRANSLATE_NOOP("BenchCommand", "decide_cpu_ms")), {}};
  vision::FeatureExtractor extractor(settings.vision.features);
  vision::FeatureMatcher matcher(settings.vision.matching);
  homing::MvhParameters mvh = settings.mvh;
  mvh.geometry_min_matches =
      std::max(mvh.geometry_min_matches, settings.vision.motion.minCorrespondences);
  std::vector<cv::Point2f> currentPoints, referencePoints;
  for (std::size_t k = 0; k < views.frames.size(); ++k) {
    homing::MvhStateMachine machine(mvh, vision::pixelScale(views.camera), 1);
    double start = threadCpu_ms();
    const vision::FeatureSet features = extractor.extract(views.frames[k]);
    extractStage.values.push_back(threadCpu_ms() - start);
    start = threadCpu_ms();
    matcher.match(features, references[k].features());
    const double match_ms = threadCpu_ms() - start;
    matchStage.values.push_back(match_ms);
    start = threadCpu_ms();
    const vision::MotionResult motion =
        vision::matchAndEstimate(features, references[k].features(), &views.camera, matcher,
                                 settings.vision.motion, currentPoints, referencePoints);
    geometryStage.values.push_back(std::max(0.0, threadCpu_ms() - start - match_ms));
    vision::MotionEstimate estimate = motion.estimate;
    if (motion.phiUnknown()) {
      estimate.phi_deg = 0.0;
      estimate.phiUnknown = true;
    }
    start = threadCpu_ms();
    machine.step(kFramePeriod_s * double(k), estimate);
    decideStage.values.push_back(threadCpu_ms() - start);
  }
  row.details = {std::move(matches),    std::move(inliers),       std::move(extractStage),
                 std::move(matchStage), std::move(geometryStage), std::move(decideStage)};
  return row;
}

}  // namespace

std::vector<BenchRow> benchHoming(const BenchInput& in) {
  std::vector<BenchRow> rows;
  const std::vector<PosePair> pairs = posePairsAlongRoute(in.world, in.frames, kReferenceAhead_m,
                                                          kLateralOffset_m, kHeadingOffset_deg);
  if (pairs.empty()) return rows;
  const int sizes[][2] = {{320, 240}, {640, 480}};
  for (const auto& size : sizes) {
    const RenderedViews views = renderViews(in.world, pairs, size[0], size[1]);
    for (vision::FeatureType type : {vision::FeatureType::Sift, vision::FeatureType::Orb}) {
      rows.push_back(benchConfiguration(views, pairs, type));
    }
    if (size[0] == 320) {
      for (Variant variant : {Variant::OneModel, Variant::NoFloorAlias, Variant::FirstPass}) {
        rows.push_back(benchConfiguration(views, pairs, vision::FeatureType::Sift, variant));
      }
    }
  }
  return rows;
}

}  // namespace retrace::app
