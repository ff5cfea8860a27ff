#include "ui/ImageConversion.h"

#include <opencv2/imgproc.hpp>

namespace retrace::ui {

QImage matToQImage(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) return {};
  if (image.channels() == 1) {
    QImage out(image.data, image.cols, image.rows, int(image.step), QImage::Format_Grayscale8);
    return out.copy();
  }
  cv::Mat rgb;
  if (image.channels() == 3) {
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB);
  } else {
    return {};
  }
  QImage out(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888);
  return out.copy();
}

}  // namespace retrace::ui
