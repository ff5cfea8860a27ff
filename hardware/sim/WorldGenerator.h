#pragma once

#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>

#include "hardware/sim/World.h"

namespace retrace::sim {

/// Where the generator finds real photographs for walls: opencv-doc's examples, which
/// scripts/install-deps.sh installs.
inline constexpr char kDefaultPhotoFolder[] = "/usr/share/doc/opencv-doc/examples/data";

/// The photographs the generator hangs on walls, by file name inside the photo folder.
QStringList generatorPhotoNames();

struct WorldGeneratorSettings {
  QString photoFolder = QString::fromLatin1(kDefaultPhotoFolder);
};

/// What a generated world is, besides its walls: the floor plan's shape and size.
struct GeneratedPlan {
  QString shape;  ///< "straight", "L", "T", "U", "Z" or "winding"
  int turns = 0;
  double routeLength_m = 0.0;
  double width_m = 0.0;
};

/// A random building of corridors with a route through it (docs/world-format.md, "Generated
/// worlds"): the same seed gives the same world. Nothing with *error when a photo is missing.
std::optional<World> generateWorld(std::uint32_t seed, const WorldGeneratorSettings& settings,
                                   QString* error, GeneratedPlan* plan = nullptr);

/// The changed conditions of `retrace experiment unseen`: the world as it might be on the day of
/// the replay, drawn from `seed`: the exposure gain scaled by a factor from 0.5 to 1.5, some boxes
/// moved along their wall or new ones added, and more people. The route is the same.
World changedConditions(const World& world, std::uint64_t seed);

}  // namespace retrace::sim
