#pragma once

class QString;

namespace retrace {

struct CameraMount;

/// The mount as an operator reads it, translated: "level (assumed)", or "pitch 9.8°, roll 3.1°
/// (estimated from the teaching run, ±0.3°)" with where it came from. `retrace route info` and the
/// window's Route mode show the same words.
QString describeMount(const CameraMount& mount);

}  // namespace retrace
