#include "core/vision/GuidedMatching.h"

#include <cmath>

#include "core/vision/EssentialRefinement.h"

namespace retrace::vision {

cv::Mat epipolarCandidates(const std::vector<cv::Vec3d>& current,
                           const std::vector<cv::Vec3d>& reference, const cv::Matx33d& R,
                           const cv::Vec3d& t, double threshold) {
  const int n = int(current.size()), m = int(reference.size());
  cv::Mat allowed(n, m, CV_8U, cv::Scalar(0));
  if (n == 0 || m == 0) return allowed;
  const cv::Matx33d E = essentialOf(R, t);
  // Per reference bearing: Eᵀ x2, the part of the Sampson denominator it contributes.
  std::vector<cv::Vec3d> Etx2(m);
  std::vector<double> denominator2(m);
  for (int j = 0; j < m; ++j) {
    Etx2[j] = E.t() * reference[j];
    denominator2[j] = Etx2[j][0] * Etx2[j][0] + Etx2[j][1] * Etx2[j][1];
  }
  const double threshold2 = threshold * threshold;
  for (int i = 0; i < n; ++i) {
    const cv::Vec3d Ex1 = E * current[i];
    const cv::Vec3d Rx1 = R * current[i];
    const double denominator1 = Ex1[0] * Ex1[0] + Ex1[1] * Ex1[1];
    unsigned char* row = allowed.ptr<unsigned char>(i);
    for (int j = 0; j < m; ++j) {
      const cv::Vec3d& x2 = reference[j];
      const double residual = x2.dot(Ex1);
      const double denominator = denominator1 + denominator2[j];
      if (!(residual * residual <= threshold2 * denominator)) continue;
      // Depths along both rays: λ2 x2 = λ1 R x1 + t. A pair without parallax (a far point, or
      // one on the line of travel) fixes no depth, and any is admitted.
      const cv::Vec3d cross = Rx1.cross(x2);
      const double parallax2 = cross.dot(cross) / (Rx1.dot(Rx1) * x2.dot(x2));
      if (parallax2 > threshold2) {
        const double depthCurrent = -x2.cross(t).dot(x2.cross(Rx1));
        const double depthReference = Rx1.cross(t).dot(cross);
        if (depthCurrent <= 0.0 || depthReference <= 0.0) continue;
      }
      row[j] = 1;
    }
  }
  return allowed;
}

}  // namespace retrace::vision
