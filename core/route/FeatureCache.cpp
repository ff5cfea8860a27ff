#include "core/route/FeatureCache.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "core/FileStorageText.h"
#include "core/InputFile.h"
#include "core/Logging.h"
#include "core/route/FileSystem.h"
#include "core/route/Route.h"

namespace retrace::route {

namespace {

constexpr const char* kCacheFormat = "retrace-features";
constexpr int kCacheVersion = 1;

/// A cache file's stamp and, when asked for, its features.
struct CacheFile {
  QString featureType;
  QString parameters;
  QByteArray imageSha1Hex;
  vision::FeatureSet features;
};

std::string nativePath(const QString& path) { return QFile::encodeName(path).toStdString(); }

/// The key that follows the stamp in a cache file (written right after it, see features()).
constexpr char kAfterStamp[] = "\nkeypoint_count:";
/// A stamp is a few short lines; decompression stops here when the key above has not come.
constexpr int kMaxStampBytes = 64 * 1024;

/// The stamp of a cache file's contents `bytes` (format, version, feature type, parameters, image
/// hash): the text before `keypoint_count`, decompressed only that far. A cache file of SIFT's
/// size holds about a megabyte of keypoints and descriptors, which cv::FileStorage parses in full
/// (some 20 ms) before it answers a single key, and `route check` asks for the stamps of every
/// image. Nothing when the key does not come within kMaxStampBytes or the data is damaged.
std::optional<QByteArray> stampText(const QByteArray& bytes) {
  auto text = gunzipIfCompressed(bytes, kMaxStampBytes, nullptr, kAfterStamp);
  if (!text) return std::nullopt;
  const qsizetype end = text->indexOf(kAfterStamp);
  if (end < 0 || end > kMaxStampBytes) return std::nullopt;
  text->truncate(end + 1);
  return text;
}

/// Reads the cache file `path` of the route folder `folder`; nothing when it is missing, and
/// nothing with `*problem` when it is unreadable, not of this format, damaged, or a link out of
/// the route folder. Files are read through readInputFile and openFileStorage, so a crafted file
/// (deeply nested, a FIFO, a gzip bomb) is refused before OpenCV parses it.
std::optional<CacheFile> readCacheFile(const QString& path, const QString& folder,
                                       bool withFeatures, QString* problem) {
  if (!QFileInfo::exists(path) && !QFileInfo(path).isSymLink()) return std::nullopt;
  if (auto outside = pathOutsideFolder(path, folder)) {
    *problem =
        QCoreApplication::translate("FeatureCache", "it leads outside the route folder, to %1")
            .arg(*outside);
    return std::nullopt;
  }
  auto bytes = readInputFile(path, input_limits::kFeatureCacheBytes, problem);
  if (!bytes) return std::nullopt;
  // Only the stamp when that is all that is asked for; a file without one is parsed whole, so its
  // problem (too deep, cut short, not YAML) is named.
  if (!withFeatures) {
    if (auto stamp = stampText(*bytes)) bytes = std::move(stamp);
  }
  try {
    cv::FileStorage in;
    if (!openFileStorage(in, *bytes, input_limits::kFeatureCacheTextBytes, problem)) {
      return std::nullopt;
    }
    if (std::string(in["format"]) != kCacheFormat || int(in["version"]) != kCacheVersion) {
      *problem =
          QCoreApplication::translate("FeatureCache", "not a feature cache file of version %1")
              .arg(kCacheVersion);
      return std::nullopt;
    }
    CacheFile file;
    file.featureType = QString::fromStdString(std::string(in["feature_type"]));
    file.parameters = QString::fromStdString(std::string(in["parameters"]));
    file.imageSha1Hex = QByteArray::fromStdString(std::string(in["image_sha1"]));
    if (withFeatures) {
      const int count = int(in["keypoint_count"]);
      cv::read(in["keypoints"], file.features.keypoints);
      // Descriptors of at most a million keypoints and 512 columns (SIFT has 128, ORB 32 bytes).
      if (count > 0 && isPlainMatrix(in["descriptors"], 1'000'000, 512)) {
        in["descriptors"] >> file.features.descriptors;
      }
      if (count < 0 || int(file.features.keypoints.size()) != count ||
          (count > 0 && file.features.descriptors.rows != count)) {
        *problem = QCoreApplication::translate(
            "FeatureCache", "the keypoints and descriptors do not match keypoint_count");
        return std::nullopt;
      }
    }
    return file;
  } catch (const cv::Exception& e) {
    *problem = QString::fromStdString(e.msg).simplified().left(200);
    return std::nullopt;
  }
}

}  // namespace

QString FeatureCache::folderName() { return QStringLiteral("features"); }

QString FeatureCache::relativeFileName(vision::FeatureType type, const QByteArray& pixelSha1) {
  return folderName() + QLatin1Char('/') + vision::featureTypeName(type) + QLatin1Char('/') +
         QString::fromLatin1(pixelSha1.toHex()) + QStringLiteral(".yml.gz");
}

FeatureCache::FeatureCache(QString routeFolder, vision::FeatureType type, QString parameters,
                           Compute compute, FileSystem* fileSystem)
    : folder_(QDir::cleanPath(routeFolder)),
      type_(type),
      parameters_(std::move(parameters)),
      compute_(std::move(compute)),
      fs_(fileSystem ? fileSystem : &FileSystem::local()) {}

QString FeatureCache::filePath(const QByteArray& pixelSha1) const {
  return folder_ + QLatin1Char('/') + relativeFileName(type_, pixelSha1);
}

FeatureCache::State FeatureCache::state(const cv::Mat& image) const {
  const QByteArray hash = imageContentHash(image);
  const QString path = filePath(hash);
  if (!QFileInfo::exists(path) && !QFileInfo(path).isSymLink()) return State::Missing;
  QString problem;
  const auto file = readCacheFile(path, folder_, false, &problem);
  if (!file || file->featureType != vision::featureTypeName(type_) ||
      file->parameters != parameters_ || file->imageSha1Hex != hash.toHex())
    return State::Stale;
  return State::Fresh;
}

vision::FeatureSet FeatureCache::features(const cv::Mat& image) {
  const QByteArray hash = imageContentHash(image);
  const QString path = filePath(hash);
  QString problem;
  if (auto file = readCacheFile(path, folder_, true, &problem)) {
    if (file->featureType == vision::featureTypeName(type_) && file->parameters == parameters_ &&
        file->imageSha1Hex == hash.toHex()) {
      ++loaded_;
      file->features.type = type_;
      return std::move(file->features);
    }
  }

  if (!problem.isEmpty()) {
    qCWarning(lcRoute).noquote() << QStringLiteral(
                                        "%1: the feature cache file cannot be used (%2); its "
                                        "features are computed again and the file rewritten")
                                        .arg(QDir::toNativeSeparators(path), problem);
  }
  vision::FeatureSet set = compute_(image);
  ++computed_;
  set.type = type_;

  // Write beside the final name, then rename: a reader never sees half a file.
  const QString dir = QFileInfo(path).path();  // features/<type>
  QString reason;
  if (auto outside = pathOutsideFolder(dir, folder_)) {
    qCWarning(lcRoute).noquote()
        << QStringLiteral(
               "%1: the feature cache is not written: it leads outside the route "
               "folder, to %2")
               .arg(QDir::toNativeSeparators(dir), *outside);
    return set;
  }
  for (const QString& d : {QFileInfo(dir).path(), dir}) {
    if (!QFileInfo::exists(d) && !fs_->makeDirectory(d, &reason)) {
      qCWarning(lcRoute) << "cannot create the feature cache" << d << reason;
      return set;
    }
  }
  const QString temporary =
      dir +
      QStringLiteral("/.tmp-%1-")
          .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0')) +
      QFileInfo(path).fileName();
  try {
    cv::FileStorage out(nativePath(temporary), cv::FileStorage::WRITE);
    if (!out.isOpened()) throw cv::Exception(0, "cannot open for writing", "", "", 0);
    out << "format" << kCacheFormat << "version" << kCacheVersion;
    out << "feature_type" << vision::featureTypeName(type_).toStdString();
    out << "parameters" << parameters_.toStdString();
    out << "image_sha1" << hash.toHex().toStdString();
    out << "image_width" << image.cols << "image_height" << image.rows;
    out << "keypoint_count" << int(set.keypoints.size());
    cv::write(out, "keypoints", set.keypoints);
    if (!set.descriptors.empty()) out << "descriptors" << set.descriptors;
    out.release();
  } catch (const cv::Exception& e) {
    qCWarning(lcRoute) << "cannot write the feature cache file" << temporary << e.what();
    fs_->removeTree(temporary, nullptr);
    return set;
  }
  if (!fs_->removeTree(path, &reason) || !fs_->rename(temporary, path, &reason)) {
    qCWarning(lcRoute) << "cannot write the feature cache file" << path << reason;
    fs_->removeTree(temporary, nullptr);
  }
  return set;
}

int FeatureCache::build(const Route& route) {
  const int before = computed_;
  for (const Waypoint& w : route.waypoints) {
    if (state(w.image) != State::Fresh) features(w.image);
  }
  return computed_ - before;
}

FeatureCache::Summary FeatureCache::inspect(const QString& routeFolder, const Route& route) {
  Summary summary;
  const QString folder = QDir::cleanPath(routeFolder);
  for (const Waypoint& w : route.waypoints) {
    const QByteArray hash = w.imageOrigin ? w.imageOrigin->pixelSha1 : imageContentHash(w.image);
    const QString path = folder + QLatin1Char('/') + relativeFileName(route.features, hash);
    QString problem;
    const auto file = readCacheFile(path, folder, false, &problem);
    if (!problem.isEmpty())
      summary.damaged << QDir::toNativeSeparators(path) + QStringLiteral(": ") + problem;
    if (file && file->imageSha1Hex == hash.toHex() &&
        file->featureType == vision::featureTypeName(route.features)) {
      ++summary.cached;
      if (!summary.parameters.contains(file->parameters)) summary.parameters << file->parameters;
    } else {
      ++summary.missing;
    }
  }
  return summary;
}

}  // namespace retrace::route
