#include "ui/route/RouteChecks.h"

#include <QCoreApplication>
#include <cmath>
#include <optional>

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(RouteChecks)
};

bool usableIntrinsics(const CameraModel& c) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto inside = [](double v, int size) { return std::isfinite(v) && v > 0.0 && v < size; };
  return positive(c.fx_px) && positive(c.fy_px) && inside(c.cx_px, c.width) &&
         inside(c.cy_px, c.height);
}

class FeatureSource {
 public:
  FeatureSource(const RouteCheckSettings& settings, vision::FeatureType type, RouteCheckMemo* memo)
      : params_(settings.features), matcher_(settings.matching), memo_(memo ? memo : &own_) {
    params_.type = type;
    typeTag_ = QByteArray::number(int(type)) + ':';
  }

  int matches(const cv::Mat& a, const cv::Mat& b) {
    const QByteArray ha = key(a);
    const QByteArray hb = key(b);
    const QByteArray key = ha + hb;
    if (const auto known = memo_->matches.constFind(key); known != memo_->matches.cend()) {
      return *known;
    }
    const int n = int(matcher_.match(features(ha, a), features(hb, b)).size());
    memo_->matches.insert(key, n);
    return n;
  }

  teach::ViewComparison compare(const cv::Mat& a, const cv::Mat& b) {
    const QByteArray ha = key(a);
    const QByteArray hb = key(b);
    const QByteArray key = ha + hb;
    if (const auto known = memo_->views.constFind(key); known != memo_->views.cend()) {
      return *known;
    }
    const teach::ViewComparison c =
        teach::compareViews(features(ha, a), features(hb, b), matcher_.params());
    memo_->views.insert(key, c);
    return c;
  }

  const vision::FeatureSet& features(const QByteArray& hash, const cv::Mat& image) {
    auto found = memo_->features.find(hash);
    if (found == memo_->features.end()) {
      if (!extractor_) extractor_.emplace(params_);
      found = memo_->features.insert(hash, extractor_->extract(image));
    }
    return *found;
  }

  QByteArray key(const cv::Mat& image) const { return typeTag_ + route::imageContentHash(image); }

 private:
  vision::FeatureExtractorParams params_;
  std::optional<vision::FeatureExtractor> extractor_;
  vision::FeatureMatcher matcher_;
  RouteCheckMemo own_;
  RouteCheckMemo* memo_;
  QByteArray typeTag_;
};
}  // namespace

std::optional<vision::FeatureSet> memoizedFeatures(const cv::Mat& image, vision::FeatureType type,
                                                   const RouteCheckMemo& memo) {
  const QByteArray key = QByteArray::number(int(type)) + ':' + route::imageContentHash(image);
  const auto found = memo.features.constFind(key);
  if (found == memo.features.cend()) return std::nullopt;
  return *found;
}

vision::FeatureSet checkedFeatures(const cv::Mat& image, vision::FeatureType type,
                                   const RouteCheckSettings& settings, RouteCheckMemo& memo) {
  FeatureSource source(settings, type, &memo);
  return source.features(source.key(image), image);
}

std::vector<RouteWarning> checkRoute(const route::Route& route, const RouteCheckSettings& settings,
                                     RouteCheckMemo* memo,
                                     std::vector<ConsecutiveMatches>* counted) {
  std::vector<RouteWarning> warnings;
  const int n = int(route.waypoints.size());
  if (counted) counted->clear();
  if (!usableIntrinsics(route.camera)) {
    const CameraModel& c = route.camera;
    warnings.push_back(
        {RouteWarning::Kind::MissingIntrinsics, -1,
         Tr::tr("The camera intrinsics are missing or unusable (fx %1 px, fy %2 px, cx %3 px, cy "
                "%4 px "
                "for %5x%6): the replay cannot recover the direction to a waypoint. Calibrate the "
                "camera (Tools > Calibrate camera) and teach again.")
             .arg(c.fx_px)
             .arg(c.fy_px)
             .arg(c.cx_px)
             .arg(c.cy_px)
             .arg(c.width)
             .arg(c.height)});
  }
  if (route.count(route::WaypointKind::Final) == 0) {
    warnings.push_back({RouteWarning::Kind::NoFinalWaypoint, n - 1,
                        n == 0
                            ? Tr::tr("The route has no waypoints.")
                            : Tr::tr("The route has no final waypoint: the replay will not align "
                                     "the heading at the end. Make waypoint %1 final.")
                                  .arg(n)});
  }
  FeatureSource source(settings, route.features, memo);
  const double hfov_deg =
      usableIntrinsics(route.camera)
          ? 2.0 * std::atan(route.camera.width / (2.0 * route.camera.fx_px)) * 180.0 / M_PI
          : 60.0;
  for (int i = 0; i + 1 < n; ++i) {
    const route::Waypoint& a = route.waypoints[size_t(i)];
    const route::Waypoint& b = route.waypoints[size_t(i + 1)];
    const double turn_deg = std::remainder(b.odometry.heading_deg - a.odometry.heading_deg, 360.0);
    if (std::abs(turn_deg) >= settings.maxTurnFraction * hfov_deg) {
      if (counted) counted->push_back({i, -1, turn_deg});
      continue;
    }
    const int matches = source.matches(a.image, b.image);
    if (counted) counted->push_back({i, matches, turn_deg});
    if (matches < settings.minMatches) {
      warnings.push_back(
          {RouteWarning::Kind::FewMatches, i + 1,
           Tr::tr("Waypoints %1 and %2 share only %3 feature matches (MVH needs %4 to "
                  "find the next waypoint): the robot will likely get lost here. "
                  "Insert a waypoint between them, or retake one.")
               .arg(i + 1)
               .arg(i + 2)
               .arg(matches)
               .arg(settings.minMatches)});
    }
  }
  for (int i = 0; i < n; ++i) {
    auto featureCount = [&](int k) {
      const cv::Mat& image = route.waypoints[size_t(k)].image;
      return int(source.features(source.key(image), image).keypoints.size());
    };
    auto compare = [&](int k, int j) {
      return source.compare(route.waypoints[size_t(j)].image, route.waypoints[size_t(k)].image);
    };
    for (const teach::ViewWarning& w :
         teach::viewWarnings(route, i, featureCount, compare, settings.views)) {
      warnings.push_back({w.kind == teach::ViewWarning::Kind::FewFeatures
                              ? RouteWarning::Kind::FewFeatures
                              : RouteWarning::Kind::LooksLike,
                          i, teach::viewWarningText(w)});
    }
  }
  return warnings;
}

}  // namespace retrace::ui
