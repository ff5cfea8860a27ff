#pragma once

#include <QImage>
#include <opencv2/core/mat.hpp>

namespace retrace::ui {

/// A deep copy of an 8-bit grey, BGR or BGRA image as a QImage (RGB888 for colour); a null
/// QImage for anything else.
QImage matToQImage(const cv::Mat& image);

}  // namespace retrace::ui
