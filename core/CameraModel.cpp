#include "core/CameraModel.h"

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <numbers>

namespace retrace {

CameraModel CameraModel::fromFov(int width, int height, double hfov_deg, double vfov_deg) {
  CameraModel m;
  m.width = width;
  m.height = height;
  const double toRad = std::numbers::pi / 180.0;
  m.fx_px = 0.5 * width / std::tan(0.5 * hfov_deg * toRad);
  m.fy_px = 0.5 * height / std::tan(0.5 * vfov_deg * toRad);
  m.cx_px = 0.5 * (width - 1);
  m.cy_px = 0.5 * (height - 1);
  return m;
}

CameraModel CameraModel::scaledTo(int newWidth, int newHeight) const {
  CameraModel m = *this;
  const double sx = double(newWidth) / width;
  const double sy = double(newHeight) / height;
  m.width = newWidth;
  m.height = newHeight;
  m.fx_px = fx_px * sx;
  m.fy_px = fy_px * sy;
  m.cx_px = (cx_px + 0.5) * sx - 0.5;
  m.cy_px = (cy_px + 0.5) * sy - 0.5;
  return m;
}

const char* mountSourceName(CameraMount::Source source) {
  switch (source) {
    case CameraMount::Source::Assumed:
      return "assumed";
    case CameraMount::Source::Calibration:
      return "calibration";
    case CameraMount::Source::Estimated:
      return "estimated";
    case CameraMount::Source::World:
      return "world";
  }
  return "assumed";
}

bool parseMountSource(const char* name, CameraMount::Source* source) {
  for (auto s : {CameraMount::Source::Assumed, CameraMount::Source::Calibration,
                 CameraMount::Source::Estimated, CameraMount::Source::World}) {
    if (std::strcmp(name, mountSourceName(s)) == 0) {
      *source = s;
      return true;
    }
  }
  return false;
}

}  // namespace retrace
