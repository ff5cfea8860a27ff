// retrace_fuzz_feature_cache: a feature cache file (features/sift/<hash>.yml.gz, read with
// cv::FileStorage) as `retrace route check` inspects it and `retrace replay` loads it. The input
// is written as the cache file of a fixed 16×16 black image in a scratch route folder; then the
// cache's state, its summary and the features are read (a stale file is computed again and
// rewritten, as in a replay).
//
// Invariant: features read from the cache have one descriptor row per keypoint.
#include <QDir>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>

#include "core/route/FeatureCache.h"
#include "core/route/Route.h"
#include "tests/fuzz/FuzzScratch.h"

namespace {

using namespace retrace;

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "retrace_fuzz_feature_cache: %s\n", what);
  std::abort();
}

vision::FeatureSet computeTwo(const cv::Mat&) {
  vision::FeatureSet set;
  set.keypoints = {cv::KeyPoint(1.f, 2.f, 3.f), cv::KeyPoint(4.f, 5.f, 3.f, 90.f)};
  set.descriptors = cv::Mat::ones(2, 4, CV_32F);
  return set;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cv::Mat image = cv::Mat::zeros(16, 16, CV_8UC1);
  static const QString folder = [] {
    const QString f = fuzz::scratchDir() + QStringLiteral("/fuzz.retrace");
    QDir().mkpath(f + QStringLiteral("/features/sift"));
    return f;
  }();
  static const QString path = folder + QLatin1Char('/') +
                              route::FeatureCache::relativeFileName(vision::FeatureType::Sift,
                                                                    route::imageContentHash(image));
  fuzz::writeFile(path, fuzz::bytesOf(data, size));

  route::Route r;
  r.features = vision::FeatureType::Sift;
  route::Waypoint w;
  w.image = image;
  r.waypoints.push_back(w);
  (void)route::FeatureCache::inspect(folder, r);

  route::FeatureCache cache(folder, vision::FeatureType::Sift, QStringLiteral("fuzz"), computeTwo);
  (void)cache.state(image);
  const vision::FeatureSet set = cache.features(image);
  if (cache.loadedCount() == 1 && !set.keypoints.empty() &&
      set.descriptors.rows != int(set.keypoints.size()))
    violated("loaded features with a descriptor count unlike the keypoint count");
  fuzz::note(cache.loadedCount() ? QStringLiteral("loaded %1 keypoints").arg(set.keypoints.size())
                                 : QStringLiteral("stale or unreadable: computed"));
  if (cache.loadedCount() + cache.computedCount() != 1) violated("neither loaded nor computed");
  return 0;
}
