#include "core/vision/MountEstimation.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "core/vision/CameraGeometry.h"
#include "core/vision/EssentialRefinement.h"

namespace retrace::vision {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(MountEstimation)
};

constexpr double kToDeg = 180.0 / std::numbers::pi;

/// What a constraint says, each kind with its own precision.
enum Kind { kTravel, kTurnAxis, kPureTurnAxis, kKinds };

/// The rotation-only model's inlier threshold (pixels).
constexpr double kRotationInlier_px = 1.5;
constexpr int kRotationRansacIterations = 300;
constexpr int kRobustIterations = 5;
/// Constraints are dropped beyond 3 robust standard deviations of their kind, never within this
/// (degrees).
constexpr double kMinRejection_deg = 1.0;
/// The robust scale of each Kind is at least this; a kind with fewer than three constraints takes
/// the default (degrees at unit weight). Travel directions and the axes of turns that also travel
/// suffer the bas-relief ambiguity of a narrow field of view (rotation traded for translation);
/// the axis of a turn on the spot does not.
constexpr double kScaleFloor_deg[kKinds] = {1.0, 0.2, 0.05};
constexpr double kScaleDefault_deg[kKinds] = {2.0, 1.0, 0.2};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + long(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

/// The rotation R that best maps bearings a onto b (b ≈ R a), over the chosen indices (Kabsch).
cv::Matx33d alignBearings(const std::vector<cv::Vec3d>& a, const std::vector<cv::Vec3d>& b,
                          const std::vector<int>& chosen) {
  cv::Matx33d m = cv::Matx33d::zeros();
  for (const int i : chosen) m += b[size_t(i)] * a[size_t(i)].t();
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(m), w, u, vt);
  const cv::Matx33d U(u), Vt(vt);
  const double det = cv::determinant(U * Vt);
  return U * cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, det < 0 ? -1.0 : 1.0) * Vt;
}

/// The angle between b and R a (radians).
double residual(const cv::Matx33d& R, const cv::Vec3d& a, const cv::Vec3d& b) {
  const cv::Vec3d r = R * a;
  return std::atan2(cv::norm(r.cross(b)), r.dot(b));
}

std::vector<int> rotationInliers(const cv::Matx33d& R, const std::vector<cv::Vec3d>& a,
                                 const std::vector<cv::Vec3d>& b, double threshold_rad) {
  std::vector<int> inliers;
  for (size_t i = 0; i < a.size(); ++i) {
    if (residual(R, a[i], b[i]) < threshold_rad) inliers.push_back(int(i));
  }
  return inliers;
}

/// The rotation alone (a turn on the spot): RANSAC over pairs of bearings, refined on the inliers.
cv::Matx33d fitRotation(const std::vector<cv::Vec3d>& a, const std::vector<cv::Vec3d>& b,
                        double threshold_rad, std::vector<int>* inliers) {
  cv::RNG rng(0x4D0E27);  // deterministic: the same matches give the same answer
  cv::Matx33d best = cv::Matx33d::eye();
  inliers->clear();
  const int n = int(a.size());
  for (int k = 0; k < kRotationRansacIterations; ++k) {
    const int i = rng.uniform(0, n), j = rng.uniform(0, n);
    if (i == j || cv::norm(a[size_t(i)].cross(a[size_t(j)])) < 1e-3) continue;
    const cv::Matx33d R = alignBearings(a, b, {i, j});
    std::vector<int> found = rotationInliers(R, a, b, threshold_rad);
    if (found.size() > inliers->size()) {
      *inliers = std::move(found);
      best = R;
    }
  }
  for (int refine = 0; refine < 2 && inliers->size() >= 3; ++refine) {
    best = alignBearings(a, b, *inliers);
    *inliers = rotationInliers(best, a, b, threshold_rad);
  }
  return best;
}

void setRotation(const cv::Matx33d& R, ViewPairMotion* motion) {
  cv::Vec3d rvec;
  cv::Rodrigues(R, rvec);
  const double angle = cv::norm(rvec);
  motion->angle_deg = angle * kToDeg;
  motion->axis = angle > 1e-12 ? rvec / angle : cv::Vec3d(0, 1, 0);
}

std::vector<cv::Vec3d> bearings(const std::vector<cv::Point2f>& normalized) {
  std::vector<cv::Vec3d> out;
  out.reserve(normalized.size());
  for (const cv::Point2f& p : normalized) out.push_back(cv::normalize(cv::Vec3d(p.x, p.y, 1.0)));
  return out;
}

struct Constraint {
  cv::Vec3d v;
  double weight = 0.0;  ///< relative precision within its kind (angle, parallax)
  Kind kind = kTravel;
  bool used = true;
  double scale = 1.0;  ///< its kind's robust standard deviation (radians at weight 1)
  bool axis() const { return kind != kTravel; }  ///< d ∥ v; else d ⟂ v
};

/// The angle by which d misses the constraint (radians).
double miss(const Constraint& c, const cv::Vec3d& d) {
  const double dot = std::clamp(std::abs(c.v.dot(d)), 0.0, 1.0);
  return c.axis() ? std::acos(dot) : std::asin(dot);
}

struct Fit {
  cv::Vec3d d{0, 1, 0};
  double smallest = 0.0, middle = 0.0;  ///< the two smallest eigenvalues of A
  int used = 0;
};

/// The d that minimises dᵀAd; `scaled`: each constraint weighed by weight / scale² (its
/// inverse variance), else by its weight alone (the geometry of the motion).
Fit fitDown(const std::vector<Constraint>& constraints, bool scaled = true) {
  cv::Matx33d A = cv::Matx33d::zeros();
  Fit fit;
  for (const Constraint& c : constraints) {
    if (!c.used) continue;
    const cv::Matx33d outer = c.v * c.v.t();
    const double w = scaled ? c.weight / (c.scale * c.scale) : c.weight;
    A += w * (c.axis() ? cv::Matx33d::eye() - outer : outer);
    ++fit.used;
  }
  cv::Mat values, vectors;
  cv::eigen(cv::Mat(A), values, vectors);  // descending
  fit.d = cv::Vec3d(vectors.at<double>(2, 0), vectors.at<double>(2, 1), vectors.at<double>(2, 2));
  if (fit.d[1] < 0.0) fit.d = -fit.d;  // pointing down: y > 0
  fit.smallest = std::max(0.0, values.at<double>(2));
  fit.middle = values.at<double>(1);
  return fit;
}

}  // namespace

std::optional<ViewPairMotion> viewPairMotion(const std::vector<cv::Point2f>& first,
                                             const std::vector<cv::Point2f>& second,
                                             const CameraModel& camera,
                                             const MountEstimationSettings& settings) {
  if (first.size() != second.size() || int(first.size()) < settings.min_inliers) return {};
  const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  std::vector<cv::Point2f> n1, n2;  // the lens model removed: normalised image coordinates
  cv::undistortPoints(first, n1, K, distortionOf(camera));
  cv::undistortPoints(second, n2, K, distortionOf(camera));
  const std::vector<cv::Vec3d> a = bearings(n1), b = bearings(n2);
  const double focal = std::sqrt(camera.fx_px * camera.fy_px);

  std::vector<int> rotationSet;
  const cv::Matx33d rotation = fitRotation(a, b, kRotationInlier_px / focal, &rotationSet);

  int essentialInliers = 0;
  cv::Mat R, t, mask;
  const cv::Mat E = cv::findEssentialMat(n1, n2, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC, 0.999,
                                         settings.ransac_threshold_px / focal, 1000, mask);
  if (E.rows >= 3 && E.cols == 3) {
    // RANSAC keeps the best minimal sample: polish it on every inlier before taking it apart.
    std::vector<cv::Vec3d> x1, x2;
    for (size_t i = 0; i < n1.size(); ++i) {
      x1.emplace_back(n1[i].x, n1[i].y, 1.0);
      x2.emplace_back(n2[i].x, n2[i].y, 1.0);
    }
    const std::vector<unsigned char> fitMask(mask.begin<uchar>(), mask.end<uchar>());
    const cv::Matx33d polished =
        refineEssential(cv::Matx33d(E.rowRange(0, 3)), x1, x2, fitMask, 10);
    essentialInliers =
        cv::recoverPose(cv::Mat(polished), n1, n2, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  }

  ViewPairMotion motion;
  if (int(rotationSet.size()) >= settings.min_inliers &&
      double(rotationSet.size()) >= settings.pure_rotation_share * essentialInliers) {
    // A turn on the spot: the rotation explains the matches, the translation is noise.
    setRotation(rotation, &motion);
    motion.pureRotation = true;
    std::vector<double> left;
    for (const int i : rotationSet) left.push_back(residual(rotation, a[size_t(i)], b[size_t(i)]));
    motion.parallax_px = median(left) * focal;
    motion.inliers = int(rotationSet.size());
    return motion;
  }
  if (essentialInliers < settings.min_inliers) return {};
  const cv::Matx33d Re(R);
  setRotation(Re, &motion);
  std::vector<double> left;
  for (int i = 0; i < mask.rows; ++i) {
    if (mask.at<uchar>(i)) left.push_back(residual(Re, a[size_t(i)], b[size_t(i)]));
  }
  motion.parallax_px = median(left) * focal;
  motion.inliers = essentialInliers;
  if (motion.parallax_px >= settings.min_parallax_px) {
    motion.travel = cv::normalize(cv::Vec3d(t.at<double>(0), t.at<double>(1), t.at<double>(2)));
  }
  return motion;
}

MountEstimate estimateMount(const std::vector<ViewPairMotion>& pairs,
                            const MountEstimationSettings& settings) {
  MountEstimate out;
  std::vector<Constraint> constraints;
  for (const ViewPairMotion& p : pairs) {
    if (p.angle_deg >= settings.min_rotation_deg) {
      constraints.push_back(
          {p.axis, std::min(p.angle_deg, 30.0) / 10.0, p.pureRotation ? kPureTurnAxis : kTurnAxis});
    }
    if (p.travel) {
      constraints.push_back({*p.travel, std::min(p.parallax_px, 30.0) / 10.0, kTravel});
    }
  }
  for (Constraint& c : constraints) c.scale = kScaleDefault_deg[c.kind] / kToDeg;
  Fit fit = fitDown(constraints);
  for (int iteration = 0; iteration < kRobustIterations && fit.used >= 3; ++iteration) {
    // Rotation axes and travel directions miss d by different amounts: a robust scale for each
    // kind (of the misses at unit weight), which weighs them against each other, and beyond
    // three of which a constraint is dropped.
    for (int kind = 0; kind < kKinds; ++kind) {
      std::vector<double> misses;
      for (const Constraint& c : constraints) {
        if (c.used && c.kind == kind) misses.push_back(miss(c, fit.d) * std::sqrt(c.weight));
      }
      const double scale = misses.size() >= 3
                               ? std::max(1.4826 * median(misses), kScaleFloor_deg[kind] / kToDeg)
                               : kScaleDefault_deg[kind] / kToDeg;
      for (Constraint& c : constraints) {
        if (c.kind == kind) c.scale = scale;
      }
    }
    bool changed = false;
    for (Constraint& c : constraints) {
      const double m = miss(c, fit.d);
      const bool keep = m * std::sqrt(c.weight) <= 3.0 * c.scale || m <= kMinRejection_deg / kToDeg;
      changed = changed || keep != c.used;
      c.used = keep;
    }
    fit = fitDown(constraints);
    if (!changed && iteration > 0) break;
  }
  for (const Constraint& c : constraints) {
    if (!c.used) {
      ++out.rejected;
    } else if (c.axis()) {
      ++out.rotations;
    } else {
      ++out.travels;
    }
  }
  out.down = fit.d;
  out.conditioning = fitDown(constraints, /*scaled=*/false).middle;
  if (fit.used < 3) {
    out.reason = Tr::tr(
                     "only %n usable pair(s) of views (a turn of %1° or more, or travel with "
                     "%2 px of parallax; at least 3 needed)",
                     nullptr, fit.used)
                     .arg(settings.min_rotation_deg)
                     .arg(settings.min_parallax_px);
    return out;
  }
  if (out.conditioning < settings.min_conditioning) {
    out.reason =
        out.rotations == 0
            ? Tr::tr(
                  "the robot did not turn by %1° or more between views and travelled in "
                  "one direction only: that fixes the camera's pitch but not its roll")
                  .arg(settings.min_rotation_deg)
            : Tr::tr(
                  "the motion leaves the floor's direction open (conditioning %1, at least %2 "
                  "needed): teach with turns")
                  .arg(out.conditioning, 0, 'g', 2)
                  .arg(settings.min_conditioning);
    return out;
  }
  // The standard error of d through the weaker of the two directions it can move: the inverse
  // variances add up in A; the spread about d (per degree of freedom, at least the kinds' scales)
  // widens it where the constraints disagree more than their scales say.
  const double variance = std::max(1.0, fit.smallest / std::max(1, fit.used - 2));
  const double uncertainty_deg = std::sqrt(variance / fit.middle) * kToDeg;
  if (uncertainty_deg > settings.max_uncertainty_deg) {
    out.reason = Tr::tr("the pairs of views disagree: ±%1° (at most ±%2°)")
                     .arg(uncertainty_deg, 0, 'f', 1)
                     .arg(settings.max_uncertainty_deg);
    return out;
  }
  CameraMount mount = mountFromDown(fit.d);
  mount.source = CameraMount::Source::Estimated;
  mount.uncertainty_deg = uncertainty_deg;
  out.mount = mount;
  return out;
}

}  // namespace retrace::vision
