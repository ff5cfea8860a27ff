#pragma once

#include <QString>
#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "hardware/sim/World.h"

namespace retrace::sim {

/// The metres covered by one tile of a texture kind when TextureSpec::tile_m is 0.
double defaultTileMetres(TextureKind kind);

/// Whether tiles of this kind may be mirrored per tile (per-tile variation that breaks the
/// repetition of regular patterns such as bricks and ceiling tiles without visible seams).
/// Bit 0: mirror in x allowed, bit 1: mirror in y allowed.
int tileMirrorMask(TextureKind kind);

/// A 64-bit mix of seeds (splitmix64), used to derive every random stream of the simulator.
std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b);

/// Generates the image of one texture tile: a square BGR (CV_8UC3) image whose side is a power of
/// two, deterministic from (worldSeed, spec.seed). Row 0 is the top of the tile. For
/// TextureKind::Image the file at spec.imagePath is loaded; on failure `error` is set and a grey
/// tile is returned.
cv::Mat generateTexture(const TextureSpec& spec, std::uint32_t worldSeed, QString* error = nullptr);

/// The clothes and face of a walking person (an upright cylinder): one tile that wraps once
/// around the cylinder and covers its height, trousers below, a shirt whose colour comes from the
/// seed, a head on top.
cv::Mat generatePersonTexture(std::uint64_t seed, double height_m);

}  // namespace retrace::sim
