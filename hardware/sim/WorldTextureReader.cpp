// The textures of a world file: the names of their kinds, generated and image textures, and
// walls that repeat another wall's texture.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <array>
#include <opencv2/imgcodecs.hpp>

#include "core/Elide.h"
#include "core/InputFile.h"
#include "core/vision/ImageDecoder.h"
#include "hardware/sim/WorldLimits.h"
#include "hardware/sim/WorldLoader.h"
#include "hardware/sim/WorldReader.h"

namespace retrace::sim {

namespace {

struct KindName {
  TextureKind kind;
  const char* name;
};
constexpr std::array<KindName, 9> kKindNames{{{TextureKind::Posters, "posters"},
                                              {TextureKind::Brick, "brick"},
                                              {TextureKind::Wood, "wood"},
                                              {TextureKind::Noise, "noise"},
                                              {TextureKind::Paint, "paint"},
                                              {TextureKind::Carpet, "carpet"},
                                              {TextureKind::CeilingTiles, "ceiling-tiles"},
                                              {TextureKind::Image, "image"},
                                              {TextureKind::Glass, "glass"}}};

QStringList kindNames() {
  QStringList names;
  for (const KindName& k : kKindNames) names << QString::fromLatin1(k.name);
  return names;
}

}  // namespace

QString textureKindName(TextureKind kind) {
  for (const KindName& k : kKindNames) {
    if (k.kind == kind) return QString::fromLatin1(k.name);
  }
  return QString();
}

std::optional<TextureKind> textureKindFromName(QStringView name) {
  for (const KindName& k : kKindNames) {
    if (name == QLatin1String(k.name)) return k.kind;
  }
  return std::nullopt;
}

namespace detail {

TextureSpec WorldReader::readTexture(const JsonField& field, bool onWall) const {
  const JsonObjectReader o = field.object({"kind", "seed", "tile_m", "path", "repeat_of"});
  TextureSpec spec;
  if (auto repeat = o.optional("repeat_of")) {
    if (!onWall)
      repeat->fail(QCoreApplication::translate("WorldLoader",
                                               "repeat_of is allowed on a wall's texture only"));
    o.requireOnly("repeat_of", QCoreApplication::translate(
                                   "WorldLoader",
                                   "a texture with repeat_of takes no other key (it is a copy "
                                   "of the other wall's texture)"));
    spec.repeatOfWall = static_cast<int>(repeat->integer(0, 1000000));
    return spec;
  }
  const JsonField kindField = o.required("kind");
  const auto kind = textureKindFromName(kindField.string());
  if (!kind) {
    kindField.fail(QCoreApplication::translate("WorldLoader",
                                               "unknown texture kind \"%1\" (expected one of: %2)")
                       .arg(elide(kindField.string()), kindNames().join(", ")));
  }
  spec.kind = *kind;
  if (spec.kind == TextureKind::Image) {
    if (auto seed = o.optional("seed")) spec.seed = readSeed(*seed);
    spec.imagePath = readImagePath(o.required("path"));
  } else {
    spec.seed = readSeed(o.required("seed"));
    if (auto path = o.optional("path")) {
      path->fail(QCoreApplication::translate("WorldLoader",
                                             "path is only for textures of kind \"image\""));
    }
  }
  if (auto tile = o.optional("tile_m")) spec.tile_m = tile->positive(kMaxSize_m);
  return spec;
}

QString WorldReader::readImagePath(const JsonField& field) const {
  if (++imageTextures_ > WorldLimits::kImageTextures) {
    field.fail(QCoreApplication::translate("WorldLoader",
                                           "more textures of kind \"image\" than a world may "
                                           "have (at most %1; see \"Limits\" in "
                                           "docs/world-format.md)")
                   .arg(WorldLimits::kImageTextures));
  }
  const QString relative = field.string();
  if (relative.isEmpty())
    field.fail(QCoreApplication::translate("WorldLoader", "must not be empty"));
  const QString path = QDir::cleanPath(QDir(baseDir_).absoluteFilePath(relative));
  if (!QFileInfo::exists(path))
    field.fail(
        QCoreApplication::translate("WorldLoader", "image file %1 does not exist").arg(path));
  // Decoding checks the header's size first, and at 1/8 size it is cheap; it proves the file is
  // an image OpenCV can read. An image under 8 pixels is decoded whole (1/8 of it is nothing).
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kImageBytes, &problem);
  if (!bytes) field.fail(QStringLiteral("%1: %2").arg(path, problem));
  const auto header = vision::readImageHeader(*bytes);
  const bool tiny = header && (header->width < 8 || header->height < 8);
  const cv::Mat probe = vision::decodeImage(
      *bytes, tiny ? cv::IMREAD_GRAYSCALE : cv::IMREAD_REDUCED_GRAYSCALE_8, &problem);
  if (probe.empty()) {
    field.fail(
        QCoreApplication::translate("WorldLoader", "%1 is not an image file that can be read: %2")
            .arg(path, problem));
  }
  return path;
}

void WorldReader::resolveRepeats(std::vector<Wall>& walls, const JsonField& list) {
  const std::vector<Wall> original = walls;
  for (size_t i = 0; i < walls.size(); ++i) {
    const int target = original[i].texture.repeatOfWall;
    if (target < 0) continue;
    const JsonField field(QJsonValue(target),
                          list.indexPath(static_cast<qsizetype>(i)) + ".texture.repeat_of");
    if (target >= static_cast<int>(walls.size())) {
      field.fail(QCoreApplication::translate("WorldLoader",
                                             "wall %1 does not exist (the world has %2 walls)")
                     .arg(target)
                     .arg(walls.size()));
    }
    if (target == static_cast<int>(i)) {
      field.fail(
          QCoreApplication::translate("WorldLoader", "a wall cannot repeat its own texture"));
    }
    const int next = original[static_cast<size_t>(target)].texture.repeatOfWall;
    if (next >= 0) {
      field.fail(
          QCoreApplication::translate("WorldLoader",
                                      "wall %1 itself repeats wall %2; name wall %2 here (no "
                                      "chains of repeat_of)")
              .arg(target)
              .arg(next));
    }
    walls[i].texture = original[static_cast<size_t>(target)].texture;
    walls[i].texture.repeatOfWall = target;
  }
}

}  // namespace detail

}  // namespace retrace::sim
