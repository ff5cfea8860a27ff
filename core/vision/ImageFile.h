#pragma once

#include <QString>
#include <opencv2/core/mat.hpp>

namespace retrace::vision {

/// Reads an image file as 8-bit BGR; an empty Mat and `error` (one line naming the file) when it
/// is missing or not a readable image.
cv::Mat readImage(const QString& path, QString* error = nullptr);

/// Writes `image` as a PNG, whatever the file's extension, atomically; false and `error` on
/// failure.
bool writePng(const QString& path, const cv::Mat& image, QString* error = nullptr);

}  // namespace retrace::vision
