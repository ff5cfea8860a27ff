// `retrace bench homing`: the per-frame cost of visual homing.
#pragma once

#include <vector>

#include "app/commands/Benchmark.h"

namespace retrace::app {

/// Median ms per homing step (one MvhEngine::step: extract the current frame's features, match
/// them against the cached reference, estimate the geometry, decide) for SIFT and ORB at 320x240
/// and 640x480. The frames and their references (the view kReferenceAhead_m further along the
/// route) are rendered beforehand and the references' features extracted beforehand, so that a
/// sample is the per-frame cost only. A second, separate pass times the stages one by one.
std::vector<BenchRow> benchHoming(const BenchInput& in);

}  // namespace retrace::app
