#pragma once

namespace retrace::sim {

/// The timing of a headless run in simulated time, so that a run gives the same result on any
/// host: a frame is taken every control period; the command it yields is sent after the modelled
/// processing latency (the robot then adds its own actuation latency, RobotSpec::latency_s).
struct SimTiming {
  double control_period_s = 0.1;
  double processing_latency_s = 0.05;
};

}  // namespace retrace::sim
