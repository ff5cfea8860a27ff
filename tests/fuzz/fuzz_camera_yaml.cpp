// retrace_fuzz_camera_yaml: a calibration file (YAML, XML or JSON) through readCameraFile(), as
// `retrace match --camera` and the calibration commands read it. The reader only takes a path,
// so each input is written to one file in a scratch folder.
//
// Invariant: a calibration it accepts has positive finite focal lengths, a positive size and
// finite distortion coefficients of an accepted count.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/vision/CameraFile.h"
#include "tests/fuzz/FuzzScratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace retrace;
  static const QString path = fuzz::scratchDir() + QStringLiteral("/camera.yml");
  fuzz::writeFile(path, fuzz::bytesOf(data, size));
  QString error;
  const auto calibration = vision::readCameraFile(path, &error);
  if (!calibration) {
    if (error.isEmpty()) {
      std::fprintf(stderr, "retrace_fuzz_camera_yaml: refused without a message\n");
      std::abort();
    }
    fuzz::note(QStringLiteral("refused: ") + error);
    return 0;
  }
  fuzz::note(QStringLiteral("accepted"));
  const CameraModel& c = calibration->camera;
  const std::size_t n = calibration->distortion.size();
  bool ok = c.fx_px > 0 && c.fy_px > 0 && std::isfinite(c.fx_px) && std::isfinite(c.fy_px) &&
            std::isfinite(c.cx_px) && std::isfinite(c.cy_px) && c.width > 0 && c.height > 0 &&
            (n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14);
  for (double d : calibration->distortion) ok = ok && std::isfinite(d);
  if (!ok) {
    std::fprintf(stderr, "retrace_fuzz_camera_yaml: accepted an invalid calibration\n");
    std::abort();
  }
  return 0;
}
