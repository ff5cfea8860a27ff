#pragma once

#include "core/run/StepTiming.h"

namespace retrace::sim {

/// The timing of a headless run in simulated time (core/run/StepTiming.h).
using SimTiming = run::StepTiming;

}  // namespace retrace::sim
