#pragma once

namespace retrace::run {

/// The timing of a run's control loop: a frame is taken every control period; the command it
/// yields is sent after the processing latency (the robot then adds its own actuation latency).
/// In simulated time these are what make a run repeatable on any host; on real hardware the
/// period is the worker's pace and the latency is the real one (the command goes out at once).
struct StepTiming {
  double control_period_s = 0.1;
  double processing_latency_s = 0.05;
};

}  // namespace retrace::run
