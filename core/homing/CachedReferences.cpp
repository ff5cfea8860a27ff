#include "core/homing/CachedReferences.h"

#include "core/route/FeatureCache.h"
#include "core/route/Route.h"

namespace retrace::homing {

QString extractorStamp(const vision::FeatureExtractorParams& p) {
  QString stamp = vision::featureTypeName(p.type);
  stamp += QStringLiteral(" max=%1").arg(p.maxFeatures);
  if (p.type == vision::FeatureType::Sift) {
    stamp += QStringLiteral(" contrast=%1 edge=%2")
                 .arg(p.siftContrastThreshold)
                 .arg(p.siftEdgeThreshold);
    if (p.siftMinKeypoints > 0 && p.siftFallbackContrastThreshold > 0.0) {
      stamp += QStringLiteral(" poor=%1@%2")
                   .arg(p.siftMinKeypoints)
                   .arg(p.siftFallbackContrastThreshold);
    }
  } else if (p.type == vision::FeatureType::Akaze) {
    stamp += QStringLiteral(" threshold=%1").arg(double(p.akazeThreshold));
  }
  return stamp;
}

std::vector<vision::ReferenceFeatures> cachedReferences(const QString& routeFolder,
                                                        const route::Route& route,
                                                        vision::FeatureExtractorParams params,
                                                        int* computed) {
  params.type = route.features;
  vision::FeatureExtractor extractor(params);
  route::FeatureCache cache(
      routeFolder, params.type, extractorStamp(params),
      [&extractor](const cv::Mat& image) { return extractor.extract(image); });
  std::vector<vision::ReferenceFeatures> references;
  references.reserve(route.waypoints.size());
  for (const route::Waypoint& w : route.waypoints) {
    references.emplace_back(cache.features(w.image), w.image.size());
  }
  if (computed) *computed = cache.computedCount();
  return references;
}

}  // namespace retrace::homing
