#include "core/vision/PaperCamera.h"

#include <cmath>
#include <numbers>

namespace retrace::vision {

CameraModel paperCamera() {
  return CameraModel::fromFov(kPaperWidth, kPaperHeight, kPaperHfov_deg, kPaperVfov_deg);
}

CameraModel nominalCamera(int width, int height) {
  CameraModel m;
  m.width = width;
  m.height = height;
  m.fx_px = 0.5 * width / std::tan(0.5 * kPaperHfov_deg * std::numbers::pi / 180.0);
  m.fy_px = m.fx_px;
  m.cx_px = 0.5 * (width - 1);
  m.cy_px = 0.5 * (height - 1);
  return m;
}

double pixelScale(const CameraModel& camera) {
  return camera.fx_px > 0.0 ? camera.fx_px / kPaperFocal_px : 1.0;
}

}  // namespace retrace::vision
