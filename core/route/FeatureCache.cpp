#include "core/route/FeatureCache.h"

#include <zlib.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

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

/// Reads a cache file; nothing when it is missing, unreadable or not of this format.
std::optional<CacheFile> readCacheFile(const QString& path, bool withFeatures) {
  if (!QFileInfo::exists(path)) return std::nullopt;
  try {
    cv::FileStorage in(nativePath(path), cv::FileStorage::READ);
    if (!in.isOpened()) return std::nullopt;
    if (std::string(in["format"]) != kCacheFormat || int(in["version"]) != kCacheVersion)
      return std::nullopt;
    CacheFile file;
    file.featureType = QString::fromStdString(std::string(in["feature_type"]));
    file.parameters = QString::fromStdString(std::string(in["parameters"]));
    file.imageSha1Hex = QByteArray::fromStdString(std::string(in["image_sha1"]));
    if (withFeatures) {
      const int count = int(in["keypoint_count"]);
      cv::read(in["keypoints"], file.features.keypoints);
      if (count > 0) in["descriptors"] >> file.features.descriptors;
      if (count < 0 || int(file.features.keypoints.size()) != count ||
          (count > 0 && file.features.descriptors.rows != count))
        return std::nullopt;
    }
    return file;
  } catch (const cv::Exception& e) {
    qCDebug(lcRoute) << "unreadable feature cache file" << path << e.what();
    return std::nullopt;
  }
}

/// The key that follows the stamp in a cache file (written right after it, see features()).
constexpr std::string_view kAfterStamp = "\nkeypoint_count:";
/// A stamp is a few short lines; reading stops here when the key above has not come.
constexpr std::size_t kMaxStampBytes = 64 * 1024;

/// Reads only the stamp of a cache file (format, version, feature type, parameters, image hash):
/// the text before `keypoint_count`, decompressed with zlib (which reads uncompressed files as
/// they are) and parsed on its own. A cache file of SIFT's size holds about a megabyte of
/// keypoints and descriptors, which cv::FileStorage parses in full (some 20 ms) before it answers
/// a single key; `route check` asks for the stamps of every image. Nothing when the file is
/// missing, unreadable or not of this format.
std::optional<CacheFile> readCacheStamp(const QString& path) {
  if (!QFileInfo(path).isFile()) return std::nullopt;
  gzFile in = gzopen(nativePath(path).c_str(), "rb");
  if (!in) return std::nullopt;
  std::string text;
  char chunk[4096];
  std::size_t end = std::string::npos;
  while (text.size() < kMaxStampBytes) {
    const int n = gzread(in, chunk, sizeof chunk);
    if (n <= 0) break;
    text.append(chunk, std::size_t(n));
    end = text.find(kAfterStamp);
    if (end != std::string::npos) break;
  }
  gzclose(in);
  if (end == std::string::npos) return std::nullopt;
  text.resize(end + 1);
  try {
    cv::FileStorage stamp(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!stamp.isOpened()) return std::nullopt;
    if (std::string(stamp["format"]) != kCacheFormat || int(stamp["version"]) != kCacheVersion)
      return std::nullopt;
    CacheFile file;
    file.featureType = QString::fromStdString(std::string(stamp["feature_type"]));
    file.parameters = QString::fromStdString(std::string(stamp["parameters"]));
    file.imageSha1Hex = QByteArray::fromStdString(std::string(stamp["image_sha1"]));
    return file;
  } catch (const cv::Exception& e) {
    qCDebug(lcRoute) << "unreadable feature cache stamp" << path << e.what();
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
  if (!QFileInfo::exists(path)) return State::Missing;
  const auto file = readCacheFile(path, false);
  if (!file || file->featureType != vision::featureTypeName(type_) ||
      file->parameters != parameters_ || file->imageSha1Hex != hash.toHex())
    return State::Stale;
  return State::Fresh;
}

vision::FeatureSet FeatureCache::features(const cv::Mat& image) {
  const QByteArray hash = imageContentHash(image);
  const QString path = filePath(hash);
  if (auto file = readCacheFile(path, true)) {
    if (file->featureType == vision::featureTypeName(type_) && file->parameters == parameters_ &&
        file->imageSha1Hex == hash.toHex()) {
      ++loaded_;
      file->features.type = type_;
      return std::move(file->features);
    }
  }

  vision::FeatureSet set = compute_(image);
  ++computed_;
  set.type = type_;

  // Write beside the final name, then rename: a reader never sees half a file.
  const QString dir = QFileInfo(path).path();  // features/<type>
  QString reason;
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
    const auto file =
        readCacheStamp(folder + QLatin1Char('/') + relativeFileName(route.features, hash));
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
