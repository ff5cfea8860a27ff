#include "core/vision/ImageFile.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/AtomicFile.h"

namespace retrace::vision {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are ImageFile::tr("...").
struct ImageFile {
  Q_DECLARE_TR_FUNCTIONS(ImageFile)
};
}  // namespace

cv::Mat readImage(const QString& path, QString* error) {
  auto fail = [&](const QString& message) {
    if (error) *error = message;
    return cv::Mat();
  };
  const QFileInfo info(path);
  if (!info.exists()) return fail(ImageFile::tr("%1: no such file").arg(path));
  QFile file(path);
  if (!info.isFile() || !file.open(QIODevice::ReadOnly)) {
    return fail(ImageFile::tr("%1: cannot be read").arg(path));
  }
  const QByteArray bytes = file.readAll();
  cv::Mat image;
  try {
    const cv::Mat buffer(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.constData()));
    if (!bytes.isEmpty()) image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) return fail(ImageFile::tr("%1: not a readable image").arg(path));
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
