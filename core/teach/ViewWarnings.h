#pragma once

#include <QString>
#include <functional>
#include <vector>

#include "core/route/Route.h"
#include "core/vision/FeatureMatcher.h"

namespace retrace::teach {

/// When a waypoint's view is one the replay will struggle with (issue 17). The same rules flag a
/// waypoint while teaching (TeachSession, in the window and with the scripted operator) and in
/// the Route mode's checks.
struct ViewWarningSettings {
  /// Fewer features than this: MVH's search needs 20 matches, and below
  /// MvhParameters::odometry_poor_features (30) the replay drives to the waypoint on odometry.
  int minFeatures = 40;
  /// Two waypoints at least this far apart (taught odometry) whose images share at least
  /// alikeMinMatches matches and alikeFraction of the fewer features, at nearly the same place in
  /// both images (their mean |v − v'| below alikeMaxDv_px, MVH's arrival threshold), look alike:
  /// near one, the replay's arrival signal has a minimum as at the other. Neighbours look alike
  /// by design, hence the distance; the same far wall seen from 2 m further is not alike, as its
  /// features have moved.
  double alikeMinDistance_m = 2.0;
  int alikeMinMatches = 40;
  double alikeFraction = 0.5;
  double alikeMaxDv_px = 4.0;
};

/// What comparing two images found: their matches, and the mean |v − v'| of those.
struct ViewComparison {
  int matches = 0;
  double mean_dv_px = 0.0;
};

/// Compares two feature sets as the warnings do (vision::FeatureMatcher with `matching`).
ViewComparison compareViews(const vision::FeatureSet& a, const vision::FeatureSet& b,
                            const vision::MatchParams& matching = {});

struct ViewWarning {
  enum class Kind { FewFeatures, LooksLike };
  Kind kind = Kind::FewFeatures;
  int waypoint = -1;  ///< 0-based
  int other = -1;     ///< LooksLike: the earlier waypoint it looks like
  int features = 0;   ///< FewFeatures: its features
  int matches = 0;    ///< LooksLike: matches between the two images
  friend bool operator==(const ViewWarning&, const ViewWarning&) = default;
};

/// One translated line saying what is wrong and what to do (waypoints numbered from 1, as the
/// window shows them).
QString viewWarningText(const ViewWarning& warning);

/// The warnings for waypoint `i` of `route` against the waypoints before it (of those it looks
/// like, the one with the most matches). `features(k)` is the
/// number of features of waypoint k's image; `compare(k, i)` compares the images of k and i
/// (compareViews), asked only for pairs at least alikeMinDistance_m apart.
std::vector<ViewWarning> viewWarnings(const route::Route& route, int i,
                                      const std::function<int(int)>& features,
                                      const std::function<ViewComparison(int, int)>& compare,
                                      const ViewWarningSettings& settings = {});

}  // namespace retrace::teach
