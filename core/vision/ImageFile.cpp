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
/// Why `bytes` hold a truncated image that the decoder would read without a word (libjpeg fills a
/// JPEG cut short with grey and only warns); empty when they do not. A JPEG's last scan ends with
/// the end-of-image marker FF D9 (inside a scan an FF byte is always followed by 00 or a restart
/// marker), so a file cut anywhere after its last start-of-scan marker has no FF D9 after it.
QString truncationProblem(const QByteArray& bytes) {
  if (!bytes.startsWith("\xFF\xD8")) return {};  // not a JPEG
  const qsizetype lastScan = bytes.lastIndexOf("\xFF\xDA");
  if (lastScan < 0 || bytes.indexOf("\xFF\xD9", lastScan) < 0) {
    return ImageFile::tr("the JPEG file is truncated (it ends before its end-of-image marker)");
  }
  return {};
}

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
  if (const QString problem = truncationProblem(bytes); !problem.isEmpty()) {
    return fail(ImageFile::tr("%1: %2").arg(path, problem));
  }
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
