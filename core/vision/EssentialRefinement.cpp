#include "core/vision/EssentialRefinement.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/calib3d.hpp>

namespace retrace::vision {

double sampsonDistance(const cv::Matx33d& E, const cv::Vec3d& x1, const cv::Vec3d& x2) {
  const cv::Vec3d Ex1 = E * x1;
  const cv::Vec3d Etx2 = E.t() * x2;
  const double num = x2.dot(Ex1);
  const double den = Ex1[0] * Ex1[0] + Ex1[1] * Ex1[1] + Etx2[0] * Etx2[0] + Etx2[1] * Etx2[1];
  return den > 0.0 ? std::abs(num) / std::sqrt(den) : 0.0;
}

namespace {

double signedSampson(const cv::Matx33d& E, const cv::Vec3d& x1, const cv::Vec3d& x2) {
  const cv::Vec3d Ex1 = E * x1;
  const cv::Vec3d Etx2 = E.t() * x2;
  const double den = Ex1[0] * Ex1[0] + Ex1[1] * Ex1[1] + Etx2[0] * Etx2[0] + Etx2[1] * Etx2[1];
  return den > 0.0 ? x2.dot(Ex1) / std::sqrt(den) : 0.0;
}

cv::Matx33d skew(const cv::Vec3d& t) { return {0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0}; }

cv::Matx33d rodrigues(const cv::Vec3d& w) {
  cv::Matx33d R;
  cv::Rodrigues(w, R);
  return R;
}

/// Two unit vectors orthogonal to t (and to each other).
void tangentBasis(const cv::Vec3d& t, cv::Vec3d& b1, cv::Vec3d& b2) {
  const cv::Vec3d helper = std::abs(t[0]) < 0.9 ? cv::Vec3d(1, 0, 0) : cv::Vec3d(0, 1, 0);
  b1 = cv::normalize(t.cross(helper));
  b2 = cv::normalize(t.cross(b1));
}

struct Pose {
  cv::Matx33d R;
  cv::Vec3d t;
  cv::Matx33d essential() const { return essentialOf(R, t); }
};

Pose perturbed(const Pose& p, const Eigen::Matrix<double, 5, 1>& d) {
  cv::Vec3d b1, b2;
  tangentBasis(p.t, b1, b2);
  Pose q;
  q.R = rodrigues(cv::Vec3d(d[0], d[1], d[2])) * p.R;
  q.t = cv::normalize(p.t + d[3] * b1 + d[4] * b2);
  return q;
}

double cost(const Pose& p, const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
            const std::vector<int>& used) {
  const cv::Matx33d E = p.essential();
  double sum = 0.0;
  for (int i : used) {
    const double r = signedSampson(E, x1[i], x2[i]);
    sum += r * r;
  }
  return sum;
}

}  // namespace

cv::Matx33d refineEssential(const cv::Matx33d& E0, const std::vector<cv::Vec3d>& x1,
                            const std::vector<cv::Vec3d>& x2,
                            const std::vector<unsigned char>& mask, int iterations) {
  std::vector<int> used;
  for (size_t i = 0; i < mask.size() && i < x1.size(); ++i) {
    if (mask[i]) used.push_back(int(i));
  }
  if (used.size() < 6) return E0;

  // Any of the four decompositions spans the same E; start from one of them.
  cv::Mat R1, R2, t;
  cv::decomposeEssentialMat(cv::Mat(E0), R1, R2, t);
  Pose pose{cv::Matx33d(R1), cv::normalize(cv::Vec3d(t))};
  double current = cost(pose, x1, x2, used);
  double lambda = 1e-3;
  const double h = 1e-7;

  // Levenberg–Marquardt on the five degrees of freedom of E (rotation, direction of t),
  // minimizing the squared Sampson distances.
  for (int it = 0; it < iterations; ++it) {
    const cv::Matx33d E = pose.essential();
    Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Jtr = Eigen::Matrix<double, 5, 1>::Zero();
    std::array<cv::Matx33d, 5> Ek;
    for (int k = 0; k < 5; ++k) {
      Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
      d[k] = h;
      Ek[k] = perturbed(pose, d).essential();
    }
    for (int i : used) {
      const double r = signedSampson(E, x1[i], x2[i]);
      Eigen::Matrix<double, 5, 1> J;
      for (int k = 0; k < 5; ++k) J[k] = (signedSampson(Ek[k], x1[i], x2[i]) - r) / h;
      JtJ.noalias() += J * J.transpose();
      Jtr.noalias() += J * r;
    }
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Eigen::Matrix<double, 5, 5> A = JtJ;
      A.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 5, 1> step = A.ldlt().solve(-Jtr);
      const Pose candidate = perturbed(pose, step);
      const double candidateCost = cost(candidate, x1, x2, used);
      if (candidateCost < current) {
        pose = candidate;
        const double gain = current - candidateCost;
        current = candidateCost;
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        if (gain < 1e-12 * std::max(1e-30, current)) return pose.essential();
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return pose.essential();
}

namespace {

double phiOf(const Pose& p) {
  const cv::Vec3d c = -(p.R.t() * p.t);
  return std::atan2(c[0], c[2]);
}

/// The pose moved by `d` (k = 2: yaw about the camera's y axis and a turn of t about it; k = 5:
/// see perturbed()).
Pose moved(const Pose& p, const double* d, int k) {
  if (k == 5) {
    Eigen::Matrix<double, 5, 1> v;
    for (int i = 0; i < 5; ++i) v[i] = d[i];
    return perturbed(p, v);
  }
  Pose q;
  q.R = rodrigues(cv::Vec3d(0, d[0], 0)) * p.R;
  q.t = cv::normalize(rodrigues(cv::Vec3d(0, d[1], 0)) * p.t);
  return q;
}

}  // namespace

double phiUncertainty_deg(const cv::Matx33d& R, const cv::Vec3d& t,
                          const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const std::vector<unsigned char>& mask, bool planar) {
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  const int k = planar ? 2 : 5;
  std::vector<int> used;
  for (size_t i = 0; i < mask.size() && i < x1.size(); ++i) {
    if (mask[i]) used.push_back(int(i));
  }
  if (int(used.size()) <= k + 1 || cv::norm(t) < 1e-12) return kInfinite;
  const Pose pose{R, cv::normalize(t)};
  const cv::Matx33d E = pose.essential();
  const double h = 1e-6;
  std::array<cv::Matx33d, 5> Ek;
  std::array<Pose, 5> Pk;
  for (int j = 0; j < k; ++j) {
    double d[5] = {0, 0, 0, 0, 0};
    d[j] = h;
    Pk[j] = moved(pose, d, k);
    Ek[j] = Pk[j].essential();
  }
  Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(k, k);
  double sum2 = 0.0;
  for (int i : used) {
    const double r = signedSampson(E, x1[i], x2[i]);
    sum2 += r * r;
    Eigen::VectorXd J(k);
    for (int j = 0; j < k; ++j) J[j] = (signedSampson(Ek[j], x1[i], x2[i]) - r) / h;
    JtJ.noalias() += J * J.transpose();
  }
  const double sigma2 = sum2 / double(int(used.size()) - k);
  Eigen::VectorXd g(k);
  const double phi = phiOf(pose);
  for (int j = 0; j < k; ++j) g[j] = std::remainder(phiOf(Pk[j]) - phi, 2.0 * std::numbers::pi) / h;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 1e-18).all()) return kInfinite;
  const double variance = sigma2 * g.dot(ldlt.solve(g));
  if (!std::isfinite(variance) || variance < 0.0) return kInfinite;
  return std::sqrt(variance) * 180.0 / std::numbers::pi;
}

cv::Matx33d essentialOf(const cv::Matx33d& R, const cv::Vec3d& t) { return skew(t) * R; }

double phiOf_deg(const cv::Matx33d& R, const cv::Vec3d& t) {
  const cv::Vec3d c = -(R.t() * t);
  return std::atan2(c[0], c[2]) * (180.0 / std::numbers::pi);
}

}  // namespace retrace::vision
