#include "core/vision/CameraFile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/persistence.hpp>
#include <utility>

#include "core/AtomicFile.h"
#include "core/FileStorageText.h"
#include "core/InputFile.h"

namespace retrace::vision {

namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CameraFile)
};

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

/// A positive integer stored as int (or as an integral real).
std::optional<int> positiveInt(const cv::FileNode& node) {
  if (node.empty() || !(node.isInt() || node.isReal())) return std::nullopt;
  const double value = node.real();
  if (!(value >= 1.0) || value > 1e6 || value != double(int(value))) return std::nullopt;
  return int(value);
}

}  // namespace

bool CameraCalibration::needsFullDistortion() const {
  for (size_t i = 5; i < distortion.size(); ++i) {
    if (distortion[i] != 0.0) return true;
  }
  return false;
}

std::optional<CameraCalibration> readCameraFile(const QString& path, QString* error) {
  const QFileInfo info(path);
  if (!info.exists()) {
    fail(error, Tr::tr("%1: no such file").arg(path));
    return std::nullopt;
  }
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kCalibrationBytes, &problem);
  if (!bytes) {
    fail(error, Tr::tr("%1: %2").arg(path, problem));
    return std::nullopt;
  }
  cv::FileStorage fs;
  if (!openFileStorage(fs, *bytes, input_limits::kCalibrationBytes, &problem)) {
    fail(error, Tr::tr("%1: not an OpenCV calibration file: %2").arg(path, problem));
    return std::nullopt;
  }

  CameraCalibration calibration;
  CameraModel& camera = calibration.camera;
  try {
    const cv::FileNode matrixNode = fs["camera_matrix"];
    if (matrixNode.empty()) {
      fail(error, Tr::tr("%1: the key 'camera_matrix' is missing").arg(path));
      return std::nullopt;
    }
    cv::Mat K;
    if (isPlainMatrix(matrixNode, 16, 16)) matrixNode >> K;
    if (K.rows != 3 || K.cols != 3 || K.channels() != 1) {
      fail(error, Tr::tr("%1: 'camera_matrix' must be a 3×3 matrix").arg(path));
      return std::nullopt;
    }
    K.convertTo(K, CV_64F);
    camera.fx_px = K.at<double>(0, 0);
    camera.fy_px = K.at<double>(1, 1);
    camera.cx_px = K.at<double>(0, 2);
    camera.cy_px = K.at<double>(1, 2);
    if (!(camera.fx_px > 0.0) || !(camera.fy_px > 0.0) || !cv::checkRange(K)) {
      fail(error,
           Tr::tr("%1: 'camera_matrix' must have positive focal lengths fx and fy").arg(path));
      return std::nullopt;
    }

    const auto width = positiveInt(fs["image_width"]);
    const auto height = positiveInt(fs["image_height"]);
    if (!width) {
      fail(error, Tr::tr("%1: 'image_width' is missing or not a positive integer").arg(path));
      return std::nullopt;
    }
    if (!height) {
      fail(error, Tr::tr("%1: 'image_height' is missing or not a positive integer").arg(path));
      return std::nullopt;
    }
    camera.width = *width;
    camera.height = *height;

    const cv::FileNode distNode = fs["distortion_coefficients"];
    if (!distNode.empty()) {
      cv::Mat D;
      if (isPlainMatrix(distNode, 16, 16)) distNode >> D;
      const int count = int(D.total());
      if (D.empty() || D.channels() != 1 || (D.rows != 1 && D.cols != 1) ||
          (count != 4 && count != 5 && count != 8 && count != 12 && count != 14)) {
        fail(error,
             Tr::tr("%1: 'distortion_coefficients' must hold 4, 5, 8, 12 or 14 values").arg(path));
        return std::nullopt;
      }
      D.convertTo(D, CV_64F);
      if (!cv::checkRange(D)) {
        fail(error, Tr::tr("%1: 'distortion_coefficients' are not finite").arg(path));
        return std::nullopt;
      }
      calibration.distortion.assign(D.ptr<double>(), D.ptr<double>() + count);
      camera.k1 = calibration.distortion[0];
      camera.k2 = calibration.distortion[1];
      camera.p1 = calibration.distortion[2];
      camera.p2 = calibration.distortion[3];
      if (count >= 5) camera.k3 = calibration.distortion[4];
    }

    // Optional: how the camera sits on the robot (Retrace's own keys; OpenCV's tools ignore them).
    const std::pair<const char*, double*> mountKeys[] = {
        {"camera_pitch_deg", &camera.mount.pitch_deg}, {"camera_roll_deg", &camera.mount.roll_deg}};
    for (const auto& [key, value] : mountKeys) {
      const cv::FileNode node = fs[key];
      if (node.empty()) continue;
      if (!(node.isReal() || node.isInt()) || !std::isfinite(node.real()) ||
          std::abs(node.real()) > kMaxMountAngle_deg) {
        fail(error, Tr::tr("%1: '%2' must be a number of degrees within ±%3")
                        .arg(path, QLatin1String(key))
                        .arg(kMaxMountAngle_deg));
        return std::nullopt;
      }
      *value = node.real();
      camera.mount.source = CameraMount::Source::Calibration;
    }
  } catch (const cv::Exception& ex) {
    fail(error, Tr::tr("%1: %2").arg(path, QString::fromStdString(ex.msg).simplified()));
    return std::nullopt;
  }
  return calibration;
}

bool writeCameraFile(const QString& path, const CameraCalibration& calibration, QString* error) {
  const CameraModel& c = calibration.camera;
  std::string text;
  try {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "image_width" << c.width;
    fs << "image_height" << c.height;
    fs << "camera_matrix"
       << cv::Mat(cv::Matx33d(c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0));
    std::vector<double> d = calibration.distortion;
    if (d.empty()) d = {c.k1, c.k2, c.p1, c.p2, c.k3};
    fs << "distortion_coefficients" << cv::Mat(d).clone();
    if (c.mount.source == CameraMount::Source::Calibration || !c.mount.isLevel()) {
      fs << "camera_pitch_deg" << c.mount.pitch_deg;
      fs << "camera_roll_deg" << c.mount.roll_deg;
    }
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& ex) {
    return fail(error, Tr::tr("%1: %2").arg(path, QString::fromStdString(ex.msg).simplified()));
  }
  return writeFileAtomically(path, QByteArray(text.data(), qsizetype(text.size())), error);
}

std::vector<cv::Point2f> undistortPixels(const std::vector<cv::Point2f>& points,
                                         const CameraCalibration& calibration,
                                         const CameraModel* into) {
  if (points.empty()) return {};
  const CameraModel& c = calibration.camera;
  const CameraModel& p = into ? *into : c;
  const cv::Matx33d K(c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0);
  const cv::Matx33d P(p.fx_px, 0.0, p.cx_px, 0.0, p.fy_px, p.cy_px, 0.0, 0.0, 1.0);
  std::vector<double> d = calibration.distortion;
  if (d.empty()) d = {c.k1, c.k2, c.p1, c.p2, c.k3};
  std::vector<cv::Point2f> out;
  cv::undistortPoints(points, out, K, d, cv::noArray(), P);
  return out;
}

}  // namespace retrace::vision
