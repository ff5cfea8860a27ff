// `retrace bench route-check`: how long `retrace route check` takes on a long route.
#pragma once

#include <vector>

#include "app/commands/Benchmark.h"

namespace retrace::app {

/// Median ms per `route check` of a route of `in.waypoints` waypoints (320x240 grey images
/// rendered along the world's route, saved as `retrace teach` saves them), without and with a
/// feature cache of SIFT's size (500 keypoints, 128 float descriptors per image). A sample is
/// what the command does: RouteStorage::load() (route.json and every image read, decoded and
/// checked, on as many threads as there are cores) and FeatureCache::inspect(). Its CPU time is
/// the whole process's. Building the route is setup, outside the samples.
std::vector<BenchRow> benchRouteCheck(const BenchInput& in);

}  // namespace retrace::app
