#include "core/teach/ViewWarnings.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace retrace::teach {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ViewWarnings)
};
}  // namespace

QString viewWarningText(const ViewWarning& w) {
  if (w.kind == ViewWarning::Kind::FewFeatures) {
    return Tr::tr(
               "Waypoint %1 sees only %2 features (a blank wall?): the replay cannot find it "
               "by sight and will drive to it on odometry. Stop earlier, while the view is "
               "richer, face something with texture, or add a waypoint before it.")
        .arg(w.waypoint + 1)
        .arg(w.features);
  }
  return Tr::tr(
             "Waypoint %1 looks like waypoint %2 (%3 matches): the replay may take one for "
             "the other. Face something that tells them apart, or add a waypoint between "
             "them.")
      .arg(w.waypoint + 1)
      .arg(w.other + 1)
      .arg(w.matches);
}

ViewComparison compareViews(const vision::FeatureSet& a, const vision::FeatureSet& b,
                            const vision::MatchParams& matching) {
  vision::FeatureMatcher matcher(matching);
  const std::vector<cv::DMatch> found = matcher.match(a, b);
  ViewComparison c;
  c.matches = int(found.size());
  for (const cv::DMatch& m : found) {
    c.mean_dv_px +=
        std::abs(a.keypoints[size_t(m.queryIdx)].pt.y - b.keypoints[size_t(m.trainIdx)].pt.y);
  }
  if (c.matches > 0) c.mean_dv_px /= c.matches;
  return c;
}

std::vector<ViewWarning> viewWarnings(const route::Route& route, int i,
                                      const std::function<int(int)>& features,
                                      const std::function<ViewComparison(int, int)>& compare,
                                      const ViewWarningSettings& s) {
  std::vector<ViewWarning> out;
  if (i < 0 || i >= int(route.waypoints.size())) return out;
  const int own = features(i);
  if (own < s.minFeatures) {
    ViewWarning w;
    w.kind = ViewWarning::Kind::FewFeatures;
    w.waypoint = i;
    w.features = own;
    out.push_back(w);
  }
  // The one it looks most like, if any.
  ViewWarning alike;
  const Pose2D& at = route.waypoints[size_t(i)].odometry;
  for (int k = 0; k < i; ++k) {
    const Pose2D& other = route.waypoints[size_t(k)].odometry;
    if (std::hypot(other.x_m - at.x_m, other.z_m - at.z_m) < s.alikeMinDistance_m) continue;
    const int fewer = std::min(own, features(k));
    if (fewer < s.alikeMinMatches) continue;
    const ViewComparison c = compare(k, i);
    const int n = c.matches;
    if (n >= s.alikeMinMatches && n >= s.alikeFraction * fewer && c.mean_dv_px < s.alikeMaxDv_px &&
        n > alike.matches) {
      alike.kind = ViewWarning::Kind::LooksLike;
      alike.waypoint = i;
      alike.other = k;
      alike.matches = n;
    }
  }
  if (alike.other >= 0) out.push_back(alike);
  return out;
}

}  // namespace retrace::teach
