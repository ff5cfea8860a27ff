#include "core/vision/PlanarMotion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "core/vision/EssentialRefinement.h"

namespace retrace::vision {

namespace {

// The essential matrix of a planar motion has four non-zero entries:
//   E = [[0, -tz, 0], [a, 0, b], [0, tx, 0]],  a = tz cosθ + tx sinθ,  b = tz sinθ - tx cosθ,
// so x2ᵀ E x1 = 0 is linear in q = (tz, a, b, tx), with the constraint a² + b² = tx² + tz².
cv::Vec4d coefficients(const cv::Vec3d& x1, const cv::Vec3d& x2) {
  return {-x2[0] * x1[1], x2[1] * x1[0], x2[1] * x1[2], x2[2] * x1[1]};
}

double constraint(const cv::Vec4d& p, const cv::Vec4d& q) {  // pᵀ D q, D = diag(-1, 1, 1, -1)
  return -p[0] * q[0] + p[1] * q[1] + p[2] * q[2] - p[3] * q[3];
}

PlanarMotion motionOf(const cv::Vec4d& q) {
  const double tz = q[0], a = q[1], b = q[2], tx = q[3];
  return {std::atan2(a * tx + b * tz, a * tz - b * tx), std::atan2(tx, tz)};
}

/// The planar motions (up to the sign of t) through two correspondences.
std::vector<PlanarMotion> solveTwoPoint(const cv::Vec3d& a1, const cv::Vec3d& a2,
                                        const cv::Vec3d& b1, const cv::Vec3d& b2) {
  const cv::Vec4d ca = coefficients(a1, a2), cb = coefficients(b1, b2);
  const cv::Matx<double, 2, 4> A(ca[0], ca[1], ca[2], ca[3], cb[0], cb[1], cb[2], cb[3]);
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(A), w, u, vt, cv::SVD::FULL_UV);
  const cv::Vec4d n1(vt.at<double>(2, 0), vt.at<double>(2, 1), vt.at<double>(2, 2),
                     vt.at<double>(2, 3));
  const cv::Vec4d n2(vt.at<double>(3, 0), vt.at<double>(3, 1), vt.at<double>(3, 2),
                     vt.at<double>(3, 3));
  // (n1 + s n2)ᵀ D (n1 + s n2) = 0: a quadratic in s.
  const double qa = constraint(n2, n2), qb = 2.0 * constraint(n1, n2), qc = constraint(n1, n1);
  std::vector<PlanarMotion> out;
  if (std::abs(qa) < 1e-12) {
    if (std::abs(qb) > 1e-12) out.push_back(motionOf(n1 + (-qc / qb) * n2));
    return out;
  }
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return out;
  const double root = std::sqrt(disc);
  for (double s : {(-qb + root) / (2.0 * qa), (-qb - root) / (2.0 * qa)}) {
    out.push_back(motionOf(n1 + s * n2));
  }
  return out;
}

double truncatedCost(const PlanarMotion& m, const std::vector<cv::Vec3d>& x1,
                     const std::vector<cv::Vec3d>& x2, double band) {
  const cv::Matx33d E = planarEssential(m);
  double sum = 0.0;
  for (size_t i = 0; i < x1.size(); ++i) {
    const double d = sampsonDistance(E, x1[i], x2[i]);
    sum += std::min(d * d, band * band);
  }
  return sum;
}

/// The direction of travel through one correspondence when the rotation is known: t ⟂ (R x1) × x2
/// in the x–z plane (up to its sign).
double solveOnePoint(double theta_rad, const cv::Vec3d& x1, const cv::Vec3d& x2) {
  const cv::Vec3d n = (planarRotation(theta_rad) * x1).cross(x2);
  return std::atan2(-n[2], n[0]);
}

/// Gauss–Newton on (θ, α) over the points within `band` of the current model; on α alone when
/// `fixTheta`.
PlanarMotion polish(PlanarMotion m, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, double band, bool fixTheta) {
  constexpr double h = 1e-6;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const cv::Matx33d E = planarEssential(m);
    const cv::Matx33d Et = planarEssential({m.theta_rad + h, m.alpha_rad});
    const cv::Matx33d Ea = planarEssential({m.theta_rad, m.alpha_rad + h});
    cv::Matx22d JtJ = cv::Matx22d::zeros();
    cv::Vec2d Jtr(0, 0);
    for (size_t i = 0; i < x1.size(); ++i) {
      // Signed Sampson residual: the algebraic error over the gradient norm.
      const auto residual = [&](const cv::Matx33d& M) {
        const cv::Vec3d Ex1 = M * x1[i], Etx2 = M.t() * x2[i];
        const double g = Ex1[0] * Ex1[0] + Ex1[1] * Ex1[1] + Etx2[0] * Etx2[0] + Etx2[1] * Etx2[1];
        return g > 0.0 ? x2[i].dot(Ex1) / std::sqrt(g) : 0.0;
      };
      const double r = residual(E);
      if (std::abs(r) > band) continue;
      const cv::Vec2d J(fixTheta ? 0.0 : (residual(Et) - r) / h, (residual(Ea) - r) / h);
      JtJ += J * J.t();
      Jtr += J * r;
    }
    JtJ(0, 0) += 1e-12;
    JtJ(1, 1) += 1e-12;
    const cv::Vec2d step = JtJ.solve(Jtr, cv::DECOMP_SVD);
    const PlanarMotion next{m.theta_rad - step[0], m.alpha_rad - step[1]};
    if (!(truncatedCost(next, x1, x2, band) <= truncatedCost(m, x1, x2, band))) break;
    m = next;
    if (std::abs(step[0]) + std::abs(step[1]) < 1e-9) break;
  }
  return m;
}

/// Depths of a correspondence in both views (x2 λ2 = R x1 λ1 + t), least squares.
bool inFront(const cv::Matx33d& R, const cv::Vec3d& t, const cv::Vec3d& x1, const cv::Vec3d& x2) {
  const cv::Vec3d r1 = R * x1;
  // λ1 r1 - λ2 x2 = -t
  const double a11 = r1.dot(r1), a12 = -r1.dot(x2), a22 = x2.dot(x2);
  const double b1 = -r1.dot(t), b2 = x2.dot(t);
  const double det = a11 * a22 - a12 * a12;
  if (std::abs(det) < 1e-12) return false;
  const double l1 = (b1 * a22 - a12 * b2) / det;
  const double l2 = (a11 * b2 - a12 * b1) / det;
  return l1 > 0.0 && l2 > 0.0;
}

}  // namespace

cv::Matx33d planarRotation(double theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return {c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c};
}

cv::Vec3d planarTranslation(double alpha_rad) {
  return {std::sin(alpha_rad), 0.0, std::cos(alpha_rad)};
}

cv::Matx33d planarEssential(const PlanarMotion& m) {
  return essentialOf(planarRotation(m.theta_rad), planarTranslation(m.alpha_rad));
}

PlanarFit fitPlanarMotion(const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const PlanarFitParams& params) {
  PlanarFit fit;
  const int n = int(std::min(x1.size(), x2.size()));
  if (n < 2) return fit;
  cv::RNG rng(0x5eed);
  double best = std::numeric_limits<double>::infinity();
  PlanarMotion bestMotion;
  int needed = params.maxIterations;
  const bool fixed = params.fixedTheta_rad.has_value();
  for (int iteration = 0; iteration < std::min(needed, params.maxIterations); ++iteration) {
    const int i = rng.uniform(0, n);
    std::vector<PlanarMotion> hypotheses;
    if (fixed) {
      hypotheses.push_back(
          {*params.fixedTheta_rad, solveOnePoint(*params.fixedTheta_rad, x1[i], x2[i])});
    } else {
      int j = rng.uniform(0, n - 1);
      if (j >= i) ++j;
      hypotheses = solveTwoPoint(x1[i], x2[i], x1[j], x2[j]);
    }
    for (const PlanarMotion& m : hypotheses) {
      const double cost = truncatedCost(m, x1, x2, params.threshold);
      if (cost >= best) continue;
      best = cost;
      bestMotion = m;
      const cv::Matx33d E = planarEssential(m);
      int inliers = 0;
      for (int k = 0; k < n; ++k) inliers += sampsonDistance(E, x1[k], x2[k]) < params.threshold;
      const double w = double(inliers) / n;
      const double miss = 1.0 - (fixed ? w : w * w);  // a sample of one point or of two
      if (miss <= 1e-9) {
        needed = iteration + 1;
      } else {
        needed = int(std::ceil(std::log(1.0 - params.confidence) / std::log(miss)));
      }
    }
  }
  if (!std::isfinite(best)) return fit;
  return finishPlanarFit(bestMotion, x1, x2, params);
}

PlanarFit finishPlanarFit(const PlanarMotion& start, const std::vector<cv::Vec3d>& x1,
                          const std::vector<cv::Vec3d>& x2, const PlanarFitParams& params) {
  PlanarFit fit;
  const int n = int(std::min(x1.size(), x2.size()));
  const bool fixed = params.fixedTheta_rad.has_value();
  PlanarMotion m = polish(start, x1, x2, params.refineBand * params.threshold, fixed);
  const cv::Matx33d E = planarEssential(m);
  fit.inliers.assign(size_t(n), 0);
  for (int k = 0; k < n; ++k) fit.inliers[k] = sampsonDistance(E, x1[k], x2[k]) < params.threshold;
  fit.inlierCount = int(std::count(fit.inliers.begin(), fit.inliers.end(), 1));

  // E fixes t up to its sign: keep the sign that puts most inliers in front of both views.
  const cv::Matx33d R = planarRotation(m.theta_rad);
  int front = 0, back = 0;
  const cv::Vec3d t = planarTranslation(m.alpha_rad);
  for (int k = 0; k < n; ++k) {
    if (!fit.inliers[k]) continue;
    front += inFront(R, t, x1[k], x2[k]);
    back += inFront(R, -t, x1[k], x2[k]);
  }
  if (back > front) m.alpha_rad += m.alpha_rad > 0.0 ? -CV_PI : CV_PI;
  fit.motion = m;
  fit.ok = fit.inlierCount >= 2;  // no point in front of either: a pure rotation
  return fit;
}

double planarRotationOnly(const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const std::vector<unsigned char>& mask) {
  std::vector<double> differences;
  for (size_t i = 0; i < std::min(x1.size(), x2.size()); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    differences.push_back(std::atan2(x2[i][0], x2[i][2]) - std::atan2(x1[i][0], x1[i][2]));
  }
  if (differences.empty()) return 0.0;
  const auto mid = differences.begin() + differences.size() / 2;
  std::nth_element(differences.begin(), mid, differences.end());
  return *mid;
}

}  // namespace retrace::vision
