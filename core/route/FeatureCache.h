#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <functional>

#include "core/vision/Features.h"

namespace retrace::route {

class FileSystem;
struct Route;

/// The features of a route's reference images, kept on disk beside them so that a replay does not
/// extract them again. One file per image and feature type,
/// `features/<type>/<SHA-1 of the pixels>.yml.gz` (cv::FileStorage), stamped with the feature type,
/// the extractor's parameters and the image's hash. A file is used only when all three match;
/// otherwise the features are computed again and the file rewritten. Because files are named by
/// content, reordering or inserting waypoints keeps the cache valid, and a changed image simply
/// has no file yet.
///
/// The cache does not know any extractor: it calls the function it is given.
class FeatureCache {
 public:
  using Compute = std::function<vision::FeatureSet(const cv::Mat& image)>;

  /// The cache folder inside a route folder: "features".
  static QString folderName();
  /// An image's cache file, relative to the route folder: "features/sift/<hex>.yml.gz".
  static QString relativeFileName(vision::FeatureType type, const QByteArray& pixelSha1);

  /// A cache in `routeFolder` for features of `type` computed by `compute`. `parameters` names
  /// the extractor's settings (e.g. "nfeatures=0 contrast=0.04"); a change of them makes every
  /// cached file stale. The folder must exist; the cache creates features/<type>/ when it writes.
  FeatureCache(QString routeFolder, vision::FeatureType type, QString parameters, Compute compute,
               FileSystem* fileSystem = nullptr);

  enum class State {
    Fresh,    ///< a file for this image, type and parameters
    Stale,    ///< a file for this image, but of other parameters, unreadable or damaged
    Missing,  ///< no file for this image
  };
  State state(const cv::Mat& image) const;

  /// The image's features: read from the cache when fresh, else computed and written to it. A
  /// cache that cannot be written only costs time (logged on retrace.core.route).
  vision::FeatureSet features(const cv::Mat& image);

  /// Makes the cache fresh for every waypoint of `route`; returns how many were computed.
  int build(const Route& route);

  int computedCount() const { return computed_; }  ///< calls of the compute function so far
  int loadedCount() const { return loaded_; }      ///< features read from the cache so far

  /// What a route folder's cache holds for the route's images and feature type, whatever the
  /// parameters (`retrace route check` reports it). Reads only each file's stamp (the lines before
  /// the features), so a file whose features are damaged counts as cached here; features() finds
  /// that out and computes them again.
  struct Summary {
    int cached = 0;          ///< images with a readable file of the route's feature type
    int missing = 0;         ///< images without one (or with an unreadable one)
    QStringList parameters;  ///< the distinct extractor parameters of the cached files
    QStringList damaged;     ///< "FILE: problem" for each file that cannot be used (rebuilt)
  };
  static Summary inspect(const QString& routeFolder, const Route& route);

 private:
  QString filePath(const QByteArray& pixelSha1) const;

  QString folder_;
  vision::FeatureType type_;
  QString parameters_;
  Compute compute_;
  FileSystem* fs_;
  int computed_ = 0;
  int loaded_ = 0;
};

}  // namespace retrace::route
