#pragma once

#include <QString>
#include <vector>

#include "core/vision/FeatureExtractor.h"
#include "core/vision/ReferenceFeatures.h"

namespace retrace::route {
struct Route;
}

namespace retrace::homing {

/// The extractor settings that decide a feature file's contents, as the feature cache stamps
/// them (e.g. "sift max=1000 contrast=0.04 edge=10 poor=400@0.02").
QString extractorStamp(const vision::FeatureExtractorParams& params);

/// The route's reference features in waypoint order, read from the feature cache in
/// `routeFolder` (route-format.md) where it is fresh, else extracted and written back, so that a
/// replay extracts each reference image at most once across runs. `computed` (optional) receives
/// how many were extracted. The feature type is the route's.
std::vector<vision::ReferenceFeatures> cachedReferences(const QString& routeFolder,
                                                        const route::Route& route,
                                                        vision::FeatureExtractorParams params,
                                                        int* computed = nullptr);

}  // namespace retrace::homing
