#pragma once

#include <QByteArray>
#include <QHash>
#include <QString>
#include <optional>
#include <vector>

#include "core/homing/MvhParameters.h"
#include "core/route/Route.h"
#include "core/teach/ViewWarnings.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"

namespace retrace::ui {

/// Something about a route that will likely make its replay fail, found before the replay.
struct RouteWarning {
  enum class Kind {
    NoFinalWaypoint,    ///< nothing to align the heading at; the replay never "finishes"
    FewMatches,         ///< two consecutive images share too few features: the robot gets lost
    MissingIntrinsics,  ///< no usable focal length or principal point: no geometry
    FewFeatures,        ///< a waypoint's image has too few features (teach::ViewWarnings)
    LooksLike,          ///< a waypoint's image looks like a distant waypoint's
  };
  Kind kind;
  int waypoint = -1;  ///< the waypoint concerned (0-based); -1 for the route as a whole
  QString message;    ///< one translated line
};

/// How the checks match images: as MVH does (MvhEngine's defaults, route's feature type).
struct RouteCheckSettings {
  vision::FeatureExtractorParams features;
  vision::MatchParams matching;
  /// Fewest matches between waypoint i's image and waypoint i + 1's. MVH accepts a view of the
  /// next waypoint only with MvhParameters::search_min_matches matches (the paper's "at least 20
  /// matched SIFT features"); the robot arrives at waypoint i seeing about image i, so fewer than
  /// that between the two references means its search for i + 1 will likely not succeed.
  int minMatches = homing::MvhParameters{}.search_min_matches;
  /// Only images whose taught headings differ by less than this fraction of the camera's
  /// horizontal field of view are compared. Across a wider turn (at a stop waypoint) the two
  /// views do not overlap by design: the replay turns on the spot and searches for the next
  /// image, which two reference images alone cannot predict.
  double maxTurnFraction = 0.5;
  /// The views the replay will struggle with, as teaching flags them.
  teach::ViewWarningSettings views;
};

/// What the checks computed, keyed by image content (imageContentHash()), so that checking again
/// after an edit extracts and matches only the new pairs. Keep one per route view.
struct RouteCheckMemo {
  QHash<QByteArray, vision::FeatureSet> features;  ///< by pixel hash (and feature type)
  QHash<QByteArray, int> matches;                  ///< by the two hashes, concatenated
  /// The view warnings' comparisons (teach::compareViews), keyed likewise.
  QHash<QByteArray, teach::ViewComparison> views;
};

/// The features of `image` as the checks extract them (the type given, the settings' extractor),
/// from the memo when it has them; added to it otherwise. The Route mode draws these.
vision::FeatureSet checkedFeatures(const cv::Mat& image, vision::FeatureType type,
                                   const RouteCheckSettings& settings, RouteCheckMemo& memo);

/// The features of `image` when the memo has them already; nothing otherwise (nothing is
/// extracted, so that the GUI thread can ask without stalling).
std::optional<vision::FeatureSet> memoizedFeatures(const cv::Mat& image, vision::FeatureType type,
                                                   const RouteCheckMemo& memo);

/// What the checks found between consecutive waypoints i and i + 1.
struct ConsecutiveMatches {
  int waypoint = 0;     ///< i
  int matches = -1;     ///< -1: not compared, the taught turn between them is too wide
  double turn_deg = 0;  ///< taught heading change from i to i + 1
};

/// Checks `route` for what will likely make its replay fail: no final waypoint, two consecutive
/// images with fewer than settings.minMatches matches between them (pairs across a wide turn are
/// not compared; see maxTurnFraction), missing camera intrinsics, and the views that teaching
/// flags (teach::viewWarnings: too few features, or like a distant waypoint's).
/// A pure function of the route (the memo only saves work); an empty list means nothing found.
/// `counted` (optional) receives the match count of every consecutive pair.
std::vector<RouteWarning> checkRoute(const route::Route& route,
                                     const RouteCheckSettings& settings = {},
                                     RouteCheckMemo* memo = nullptr,
                                     std::vector<ConsecutiveMatches>* counted = nullptr);

}  // namespace retrace::ui
