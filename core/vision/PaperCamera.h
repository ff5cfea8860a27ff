#pragma once

#include "core/CameraModel.h"

namespace retrace::vision {

/// The paper's camera: |α_max| = 31.1° and |ε_max| = 23.2° (half fields of view), taken at
/// 320×240, which gives fx ≈ 265.2 px. Pixel thresholds of the method are stated at this camera.
inline constexpr double kPaperHfov_deg = 62.2;
inline constexpr double kPaperVfov_deg = 46.4;
inline constexpr int kPaperWidth = 320;
inline constexpr int kPaperHeight = 240;
/// The focal length at which pixel thresholds are stated (the paper's camera at 320×240).
inline constexpr double kPaperFocal_px = 265.2;

/// The paper's camera at 320×240.
CameraModel paperCamera();

/// The camera assumed when none is given: the paper's horizontal field of view (62.2°) across
/// `width`, square pixels (fy = fx), principal point at the image centre, no distortion.
CameraModel nominalCamera(int width, int height);

/// How much larger a pixel threshold is at `camera` than at the paper's camera: fx / 265.2.
/// A threshold of 4 px at 320×240 is 8 px at 640×480.
double pixelScale(const CameraModel& camera);

}  // namespace retrace::vision
