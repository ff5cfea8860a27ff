#include "core/vision/ImageFile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/AtomicFile.h"
#include "core/vision/ImageDecoder.h"

namespace retrace::vision {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are ImageFile::tr("...").
struct ImageFile {
  Q_DECLARE_TR_FUNCTIONS(ImageFile)
};
}  // namespace

cv::Mat readImage(const QString& path, QString* error) {
  if (!QFileInfo::exists(path)) {
    if (error) *error = ImageFile::tr("%1: no such file").arg(path);
    return cv::Mat();
  }
  QString problem;
  cv::Mat image = readImageFile(path, cv::IMREAD_COLOR, &problem);
  if (image.empty() && error) *error = ImageFile::tr("%1: %2").arg(path, problem);
  return image;
}

bool writePng(const QString& path, const cv::Mat& image, QString* error) {
  auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  std::vector<unsigned char> png;
  try {
    if (image.empty() || !cv::imencode(".png", image, png)) {
      return fail(ImageFile::tr("%1: the image could not be encoded as PNG").arg(path));
    }
  } catch (const cv::Exception&) {
    return fail(ImageFile::tr("%1: the image could not be encoded as PNG").arg(path));
  }
  return writeFileAtomically(
      path, QByteArray(reinterpret_cast<const char*>(png.data()), qsizetype(png.size())), error);
}

}  // namespace retrace::vision
