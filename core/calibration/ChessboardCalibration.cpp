#include "core/calibration/ChessboardCalibration.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Logging.h"
#include "core/NaturalSort.h"
#include "core/calibration/ChessboardDetection.h"
#include "core/vision/ImageDecoder.h"

namespace retrace::calibration {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ChessboardCalibration)
};

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}
}  // namespace

struct ChessboardCalibrator::Data {
  cv::Size imageSize;
  std::vector<std::vector<cv::Point2f>> corners;  ///< one per found view
  std::vector<int> viewIndex;                     ///< index into views_ of each found view
};

ChessboardCalibrator::ChessboardCalibrator(ChessboardSettings settings)
    : settings_(settings), data_(std::make_unique<Data>()) {}

ChessboardCalibrator::~ChessboardCalibrator() = default;

int ChessboardCalibrator::foundViews() const { return int(data_->corners.size()); }

bool ChessboardCalibrator::addView(const cv::Mat& image, const QString& name, QString* error) {
  if (error) error->clear();
  lastCorners_.clear();
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return fail(error, Tr::tr("%1: not an 8-bit grey or colour image").arg(name));
  }
  if (data_->imageSize.empty()) {
    data_->imageSize = image.size();
  } else if (image.size() != data_->imageSize) {
    return fail(error, Tr::tr("%1: %2×%3 pixels, but the first view has %4×%5")
                           .arg(name)
                           .arg(image.cols)
                           .arg(image.rows)
                           .arg(data_->imageSize.width)
                           .arg(data_->imageSize.height));
  }
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  CalibrationView view;
  view.name = name;
  const std::vector<cv::Point2f> corners = findChessboard(grey, settings_, BoardSearch::Refined);
  view.boardFound = !corners.empty();
  if (view.boardFound) {
    data_->corners.push_back(corners);
    data_->viewIndex.push_back(int(views_.size()));
    for (const auto& c : corners) lastCorners_.emplace_back(c.x, c.y);
  }
  qCDebug(lcVision) << "calibration view" << name << (view.boardFound ? "found" : "no board");
  views_.push_back(view);
  return view.boardFound;
}

bool ChessboardCalibrator::addImageFile(const QString& path, QString* error) {
  QString problem;
  const cv::Mat image = vision::readImageFile(path, cv::IMREAD_GRAYSCALE, &problem);
  if (image.empty()) {
    return fail(error, Tr::tr("%1: cannot be read as an image: %2").arg(path, problem));
  }
  return addView(image, QFileInfo(path).fileName(), error);
}

std::optional<CalibrationResult> ChessboardCalibrator::calibrate(QString* error) const {
  if (data_->corners.size() < 3) {
    fail(error, Tr::tr("the board was found in %1 of %2 views; at least 3 are needed")
                    .arg(data_->corners.size())
                    .arg(views_.size()));
    return std::nullopt;
  }
  std::vector<cv::Point3f> board;
  for (int r = 0; r < settings_.inner_rows; ++r) {
    for (int c = 0; c < settings_.inner_columns; ++c) {
      board.emplace_back(float(c * settings_.square_m), float(r * settings_.square_m), 0.0f);
    }
  }
  const std::vector<std::vector<cv::Point3f>> objectPoints(data_->corners.size(), board);
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  int flags = 0;
  if (settings_.fix_aspect) {
    flags |= cv::CALIB_FIX_ASPECT_RATIO;
    K.at<double>(0, 0) = settings_.aspect_ratio;
  }
  cv::Mat D = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  CalibrationResult result;
  result.settings = settings_;
  try {
    result.rms_px = cv::calibrateCamera(objectPoints, data_->corners, data_->imageSize, K, D, rvecs,
                                        tvecs, flags);
  } catch (const cv::Exception& ex) {
    fail(error,
         Tr::tr("the calibration failed: %1").arg(QString::fromStdString(ex.msg).simplified()));
    return std::nullopt;
  }
  if (!cv::checkRange(K) || !cv::checkRange(D)) {
    fail(error, Tr::tr("the calibration failed: the solution is not finite"));
    return std::nullopt;
  }

  result.views = views_;
  result.usedViews = int(data_->corners.size());
  result.quality = assessCalibrationViews(data_->corners, rvecs, data_->imageSize);
  std::vector<double> errors;
  for (size_t i = 0; i < data_->corners.size(); ++i) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(board, rvecs[i], tvecs[i], K, D, projected);
    const double e = cv::norm(data_->corners[i], projected, cv::NORM_L2);
    const double viewError = std::sqrt(e * e / double(board.size()));
    result.views[data_->viewIndex[i]].error_px = viewError;
    errors.push_back(viewError);
  }
  std::vector<double> sorted = errors;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double threshold = std::max(settings_.bad_view_min_px, settings_.bad_view_factor * median);
  for (size_t i = 0; i < errors.size(); ++i) {
    result.views[data_->viewIndex[i]].bad = errors[i] > threshold;
  }

  CameraModel& camera = result.calibration.camera;
  camera.width = data_->imageSize.width;
  camera.height = data_->imageSize.height;
  camera.fx_px = K.at<double>(0, 0);
  camera.fy_px = K.at<double>(1, 1);
  camera.cx_px = K.at<double>(0, 2);
  camera.cy_px = K.at<double>(1, 2);
  result.calibration.distortion.assign(D.ptr<double>(), D.ptr<double>() + D.total());
  const std::vector<double>& d = result.calibration.distortion;
  camera.k1 = d[0];
  camera.k2 = d[1];
  if (d.size() >= 4) {
    camera.p1 = d[2];
    camera.p2 = d[3];
  }
  if (d.size() >= 5) camera.k3 = d[4];
  return result;
}

bool writeCalibrationFile(const QString& path, const CalibrationResult& result, QString* error) {
  const CameraModel& c = result.calibration.camera;
  std::string text;
  try {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "calibration_time" << QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
    fs << "nframes" << result.usedViews;
    fs << "image_width" << c.width;
    fs << "image_height" << c.height;
    fs << "board_width" << result.settings.inner_columns;
    fs << "board_height" << result.settings.inner_rows;
    fs << "square_size" << result.settings.square_m;
    int flags = 0;
    if (result.settings.fix_aspect) {
      fs << "aspectRatio" << result.settings.aspect_ratio;
      flags |= cv::CALIB_FIX_ASPECT_RATIO;
    }
    fs << "flags" << flags;
    fs << "camera_matrix"
       << cv::Mat(cv::Matx33d(c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0));
    fs << "distortion_coefficients" << cv::Mat(result.calibration.distortion).clone();
    fs << "avg_reprojection_error" << result.rms_px;
    std::vector<float> perView;
    for (const CalibrationView& v : result.views) {
      if (v.boardFound) perView.push_back(float(v.error_px));
    }
    fs << "per_view_reprojection_errors" << cv::Mat(perView).clone();
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& ex) {
    return fail(error, Tr::tr("%1: %2").arg(path, QString::fromStdString(ex.msg).simplified()));
  }
  return writeFileAtomically(path, QByteArray(text.data(), qsizetype(text.size())), error);
}

QStringList expandImagePattern(const QString& pattern) {
  QFileInfo info(pattern);
  QDir dir;
  QStringList filters;
  if (info.isDir()) {
    dir = QDir(pattern);
    filters = {"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.tif", "*.tiff", "*.pgm", "*.ppm"};
  } else {
    dir = info.dir();
    filters = {info.fileName()};
  }
  QStringList names = dir.entryList(filters, QDir::Files);
  sortNaturally(names);
  QStringList paths;
  for (const QString& n : names) paths << dir.filePath(n);
  return paths;
}

}  // namespace retrace::calibration
