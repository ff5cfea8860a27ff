// Loading world files: what a valid file gives, and how each kind of broken file is refused with
// the file, the JSON path of the bad value and the problem named.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hardware/sim/WorldLoader.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace::sim;

namespace {

QString fixture(const QString& name) {
  return retrace::test::sourceDir() + QStringLiteral("/tests/data/worlds/") + name;
}

QJsonObject validRoom() {
  QFile file(fixture(QStringLiteral("valid-room.json")));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

/// One step of a JSON path: a key or an array index.
struct Step {
  QString key;
  int index = -1;
};

std::vector<Step> parsePath(const QString& path) {
  std::vector<Step> steps;
  static const QRegularExpression part(QStringLiteral("([^.\\[\\]]+)|\\[(\\d+)\\]"));
  auto it = part.globalMatch(path);
  while (it.hasNext()) {
    const auto m = it.next();
    if (m.capturedLength(1) > 0) {
      steps.push_back({m.captured(1), -1});
    } else {
      steps.push_back({QString(), m.captured(2).toInt()});
    }
  }
  return steps;
}

/// `node` with the value at `steps` replaced by `value` (or removed when `value` is undefined).
QJsonValue patched(const QJsonValue& node, const std::vector<Step>& steps, size_t at,
                   const QJsonValue& value) {
  if (at == steps.size()) return value;
  const Step& step = steps[at];
  const bool last = at + 1 == steps.size();
  if (step.index >= 0) {
    QJsonArray array = node.toArray();
    if (last && value.isUndefined()) {
      array.removeAt(step.index);
    } else if (step.index >= array.size()) {
      array.append(patched(QJsonValue(), steps, at + 1, value));
    } else {
      array[step.index] = patched(array[step.index], steps, at + 1, value);
    }
    return array;
  }
  QJsonObject object = node.toObject();
  if (last && value.isUndefined()) {
    object.remove(step.key);
  } else {
    object[step.key] = patched(object.value(step.key), steps, at + 1, value);
  }
  return object;
}

}  // namespace

class TestWorldLoader : public QObject {
  Q_OBJECT

 private slots:
  void validFileLoadsWithDefaults() {
    WorldError error;
    const auto world = loadWorld(fixture(QStringLiteral("valid-room.json")), &error);
    QVERIFY2(world, qPrintable(error.message()));
    QCOMPARE(world->name, QStringLiteral("Test room"));
    QCOMPARE(world->seed, 3u);
    QVERIFY(QFileInfo(world->sourcePath).isAbsolute());
    QCOMPARE(world->walls.size(), size_t(4));
    QCOMPARE(world->walls[0].to, (Vec2{6, 0}));
    QCOMPARE(world->walls[1].height_m, 2.6);  // default: the ceiling's height
    QCOMPARE(world->walls[1].texture.tile_m, 1.5);
    QCOMPARE(world->walls[2].height_m, 2.4);
    // repeat_of copies the other wall's texture and remembers where it came from.
    TextureSpec repeated = world->walls[0].texture;
    repeated.repeatOfWall = 0;
    QCOMPARE(world->walls[3].texture, repeated);
    QCOMPARE(world->walls[3].texture.kind, TextureKind::Posters);
    QCOMPARE(world->boxes[0].size_z_m, 0.6);
    QCOMPARE(world->boxes[0].height_m, 1.1);
    QCOMPARE(world->boxes[0].yaw_deg, 10.0);
    QCOMPARE(world->actors[0].radius_m, 0.25);
    QCOMPARE(world->actors[0].height_m, 1.7);
    QVERIFY(world->actors[0].loop);
    QCOMPARE(world->doors[0].height_m, 2.1);
    QCOMPARE(world->doors[0].texture.kind, TextureKind::Wood);
    QVERIFY(!world->doors[0].isOpenAt(11.9));
    QVERIFY(world->doors[0].isOpenAt(12.0));
    QCOMPARE(world->gainAt(30.0), 0.9);
    QCOMPARE(world->markers[0].radius_m, 0.02);
    QCOMPARE(world->markers[0].y_m, 1.0);
    QCOMPARE(world->camera, CameraSpec{});
    QCOMPARE(world->robot, RobotSpec{});
    QVERIFY(world->route);
    QCOMPARE(world->route->start, (retrace::Pose2D{1, 1, 90}));
    QCOMPARE(world->route->length_m(), 5.0);
  }

  void imageTextureResolvesAgainstTheWorldsFolder() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("photos")));
    const cv::Mat photo(64, 96, CV_8UC3, cv::Scalar(30, 120, 200));
    QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("photos/poster.png")).toStdString(), photo));
    QJsonObject root = validRoom();
    root = patched(root, parsePath(QStringLiteral("walls[1].texture")), 0,
                   QJsonObject{{"kind", "image"}, {"path", "photos/poster.png"}})
               .toObject();
    WorldError error;
    const auto world = loadWorldFromJson(QJsonDocument(root).toJson(),
                                         QStringLiteral("photo-room.json"), dir.path(), &error);
    QVERIFY2(world, qPrintable(error.message()));
    QCOMPARE(world->walls[1].texture.kind, TextureKind::Image);
    QCOMPARE(world->walls[1].texture.imagePath, dir.filePath(QStringLiteral("photos/poster.png")));
    QCOMPARE(world->sourcePath, QStringLiteral("photo-room.json"));
  }

  void brokenWorldIsRefusedNamingFileAndPath_data() {
    QTest::addColumn<QString>("source");   // "file:NAME" (a fixture) or patches of valid-room
    QTest::addColumn<QString>("patches");  // {"json.path": value, ...}; "<delete>" removes
    QTest::addColumn<QString>("path");     // the JSON path the error must name
    QTest::addColumn<QString>("problem");  // a part of the problem it must state

    QTest::newRow("truncated JSON") << "file:truncated.json"
                                    << ""
                                    << ""
                                    << "not valid JSON at line ";
    QTest::newRow("top level is not an object") << "file:not-an-object.json"
                                                << ""
                                                << ""
                                                << "expected a JSON object";
    QTest::newRow("a route file, not a world") << "file:route-file.json"
                                               << ""
                                               << "format"
                                               << "expected \"retrace-world\"";
    QTest::newRow("image texture with missing file") << "file:image-missing.json"
                                                     << ""
                                                     << "walls[0].texture.path"
                                                     << "does not exist";
    QTest::newRow("wrong format") << ""
                                  << R"({"format": "world"})"
                                  << "format"
                                  << "expected \"retrace-world\", got \"world\"";
    QTest::newRow("format missing") << ""
                                    << R"({"format": "<delete>"})"
                                    << "format"
                                    << "missing";
    QTest::newRow("wrong version") << ""
                                   << R"({"version": 2})"
                                   << "version"
                                   << "version 2 is not supported";
    QTest::newRow("unknown key at top level") << ""
                                              << R"({"colour": "red"})"
                                              << "colour"
                                              << "unknown key";
    QTest::newRow("unknown key nested") << ""
                                        << R"({"walls[0].texture.colour": "red"})"
                                        << "walls[0].texture.colour"
                                        << "unknown key";
    QTest::newRow("unknown camera key") << ""
                                        << R"({"camera.fov_deg": 60})"
                                        << "camera.fov_deg"
                                        << "unknown key";
    QTest::newRow("camera pitched too far") << ""
                                            << R"({"camera.pitch_deg": 31})"
                                            << "camera.pitch_deg"
                                            << "must be between -30 and 30, got 31";
    QTest::newRow("camera rolled too far") << ""
                                           << R"({"camera.roll_deg": -15.5})"
                                           << "camera.roll_deg"
                                           << "must be between -15 and 15, got -15.5";
    QTest::newRow("camera pitch not a number") << ""
                                               << R"({"camera.pitch_deg": "10"})"
                                               << "camera.pitch_deg"
                                               << "number";
    QTest::newRow("required key missing") << ""
                                          << R"({"walls[2].from": "<delete>"})"
                                          << "walls[2].from"
                                          << "required key is missing";
    QTest::newRow("wall with 1 coordinate") << ""
                                            << R"({"walls[3].to": [5]})"
                                            << "walls[3].to"
                                            << "expected an array of 2 numbers";
    QTest::newRow("wall of zero length") << ""
                                         << R"({"walls[1].to": [6, 0]})"
                                         << "walls[1].to"
                                         << "no length";
    QTest::newRow("coordinate far away") << ""
                                         << R"({"walls[1].to": [6, 40000]})"
                                         << "walls[1].to[1]"
                                         << "between -1000 and 1000";
    QTest::newRow("negative wall height") << ""
                                          << R"({"walls[0].height_m": -2.6})"
                                          << "walls[0].height_m"
                                          << "must be positive";
    QTest::newRow("wall above the ceiling") << ""
                                            << R"({"walls[0].height_m": 3})"
                                            << "walls[0].height_m"
                                            << "above the ceiling";
    QTest::newRow("bad texture kind") << ""
                                      << R"({"walls[2].texture.kind": "marble"})"
                                      << "walls[2].texture.kind"
                                      << "unknown texture kind \"marble\"";
    QTest::newRow("texture without seed") << ""
                                          << R"({"walls[2].texture.seed": "<delete>"})"
                                          << "walls[2].texture.seed"
                                          << "missing";
    QTest::newRow("path on a generated texture") << ""
                                                 << R"({"walls[2].texture.path": "a.png"})"
                                                 << "walls[2].texture.path"
                                                 << "only for textures of kind \"image\"";
    QTest::newRow("image that is no image")
        << ""
        << R"({"walls[2].texture": {"kind": "image", "path": "broken.json"}})"
        << "walls[2].texture.path"
        << "not an image file";
    QTest::newRow("repeat_of out of range") << ""
                                            << R"({"walls[3].texture.repeat_of": 4})"
                                            << "walls[3].texture.repeat_of"
                                            << "wall 4 does not exist";
    QTest::newRow("repeat_of itself") << ""
                                      << R"({"walls[3].texture.repeat_of": 3})"
                                      << "walls[3].texture.repeat_of"
                                      << "its own texture";
    QTest::newRow("repeat_of chain") << ""
                                     << R"({"walls[2].texture": {"repeat_of": 3}})"
                                     << "walls[2].texture.repeat_of"
                                     << "wall 3 itself repeats wall 0";
    QTest::newRow("repeat_of with other keys") << ""
                                               << R"({"walls[3].texture.seed": 4})"
                                               << "walls[3].texture.seed"
                                               << "takes no other key";
    QTest::newRow("repeat_of on a box") << ""
                                        << R"({"boxes[0].texture": {"repeat_of": 0}})"
                                        << "boxes[0].texture.repeat_of"
                                        << "wall's texture only";
    QTest::newRow("box size of 2 numbers") << ""
                                           << R"({"boxes[0].size_m": [1, 1]})"
                                           << "boxes[0].size_m"
                                           << "expected an array of 3 numbers";
    QTest::newRow("box of zero width") << ""
                                       << R"({"boxes[0].size_m[0]": 0})"
                                       << "boxes[0].size_m[0]"
                                       << "must be positive";
    QTest::newRow("actor kind") << ""
                                << R"({"actors[0].kind": "dog"})"
                                << "actors[0].kind"
                                << "unknown actor kind";
    QTest::newRow("actor without path") << ""
                                        << R"({"actors[0].path": []})"
                                        << "actors[0].path"
                                        << "at least one point";
    QTest::newRow("actor loop not a bool") << ""
                                           << R"({"actors[0].loop": 1})"
                                           << "actors[0].loop"
                                           << "expected true or false";
    QTest::newRow("door on missing wall") << ""
                                          << R"({"doors[0].wall": 7})"
                                          << "doors[0].wall"
                                          << "wall 7 does not exist";
    QTest::newRow("door wider than wall") << ""
                                          << R"({"doors[0].width_m": 2.5})"
                                          << "doors[0].width_m"
                                          << "does not fit in wall 2";
    QTest::newRow("door taller than wall") << ""
                                           << R"({"doors[0].height_m": 2.5})"
                                           << "doors[0].height_m"
                                           << "higher than wall 2";
    QTest::newRow("doors overlapping")
        << ""
        << R"({"doors[1]": {"wall": 2, "at_m": 4.5, "width_m": 0.9, "opens_at_s": -1}})"
        << "doors[1].at_m"
        << "overlaps doors[0]";
    QTest::newRow("lighting times not increasing") << ""
                                                   << R"({"lighting[1].t_s": 0})"
                                                   << "lighting[1].t_s"
                                                   << "times must increase";
    QTest::newRow("lighting gain zero") << ""
                                        << R"({"lighting[0].gain": 0})"
                                        << "lighting[0].gain"
                                        << "must be positive";
    QTest::newRow("marker below the floor") << ""
                                            << R"({"markers[0].at[1]": -0.5})"
                                            << "markers[0].at[1]"
                                            << "between 0 and 2.6";
    QTest::newRow("empty route waypoints") << ""
                                           << R"({"route.waypoints": []})"
                                           << "route.waypoints"
                                           << "at least one waypoint";
    QTest::newRow("first waypoint is the start") << ""
                                                 << R"({"route.waypoints[0]": [1, 1]})"
                                                 << "route.waypoints[0]"
                                                 << "start position";
    QTest::newRow("waypoint repeated") << ""
                                       << R"({"route.waypoints[1]": [4, 1]})"
                                       << "route.waypoints[1]"
                                       << "repeats the previous waypoint";
    QTest::newRow("route start of 2 numbers") << ""
                                              << R"({"route.start": [1, 1]})"
                                              << "route.start"
                                              << "expected an array of 3 numbers";
    QTest::newRow("camera hfov 0") << ""
                                   << R"({"camera.hfov_deg": 0})"
                                   << "camera.hfov_deg"
                                   << "greater than 0";
    QTest::newRow("camera vfov 180") << ""
                                     << R"({"camera.vfov_deg": 180})"
                                     << "camera.vfov_deg"
                                     << "less than 180";
    QTest::newRow("camera width too small") << ""
                                            << R"({"camera.width": 8})"
                                            << "camera.width"
                                            << "between 16 and 4096";
    QTest::newRow("camera width fractional") << ""
                                             << R"({"camera.width": 320.5})"
                                             << "camera.width"
                                             << "whole number";
    QTest::newRow("string where number expected") << ""
                                                  << R"({"camera.noise_sigma": "2.0"})"
                                                  << "camera.noise_sigma"
                                                  << "expected a number, got a string";
    QTest::newRow("camera above the ceiling") << ""
                                              << R"({"camera.height_m": 2.6})"
                                              << "camera.height_m"
                                              << "not below the ceiling";
    QTest::newRow("robot speed negative") << ""
                                          << R"({"robot.max_speed_mps": -1})"
                                          << "robot.max_speed_mps"
                                          << "must be positive";
    QTest::newRow("robot section missing") << ""
                                           << R"({"robot": "<delete>"})"
                                           << "robot"
                                           << "missing";
    QTest::newRow("seed negative") << ""
                                   << R"({"seed": -3})"
                                   << "seed"
                                   << "between 0 and 4294967295";
    QTest::newRow("empty name") << ""
                                << R"({"name": "  "})"
                                << "name"
                                << "must not be empty";
    QTest::newRow("walls not an array") << ""
                                        << R"({"walls": {"from": [0, 0]}})"
                                        << "walls"
                                        << "expected an array, got an object";
  }

  void brokenWorldIsRefusedNamingFileAndPath() {
    QFETCH(QString, source);
    QFETCH(QString, patches);
    QFETCH(QString, path);
    QFETCH(QString, problem);

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QString file;
    if (source.startsWith(QLatin1String("file:"))) {
      file = fixture(source.mid(5));
      QVERIFY(QFileInfo::exists(file));
    } else {
      QJsonParseError parseError;
      const QJsonObject changes = QJsonDocument::fromJson(patches.toUtf8(), &parseError).object();
      QVERIFY2(parseError.error == QJsonParseError::NoError, qPrintable(parseError.errorString()));
      QJsonValue root = validRoom();
      for (auto it = changes.begin(); it != changes.end(); ++it) {
        const bool remove = it.value() == QJsonValue(QStringLiteral("<delete>"));
        root = patched(root, parsePath(it.key()), 0,
                       remove ? QJsonValue(QJsonValue::Undefined) : it.value());
      }
      file = dir.filePath(QStringLiteral("broken.json"));
      QFile out(file);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(QJsonDocument(root.toObject()).toJson());
    }

    WorldError error;
    const auto world = loadWorld(file, &error);
    QVERIFY2(!world, "the broken world was accepted");
    QCOMPARE(error.file, file);
    QCOMPARE(error.path, path);
    QVERIFY2(error.problem.contains(problem), qPrintable(error.problem));
    const QString message = error.message();
    QVERIFY(!message.contains(QLatin1Char('\n')));
    QCOMPARE(message, path.isEmpty() ? file + ": " + error.problem
                                     : file + ": " + path + ": " + error.problem);
  }

  void truncatedJsonGivesTheOffset() {
    QFile file(fixture(QStringLiteral("truncated.json")));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    WorldError error;
    QVERIFY(!loadWorldFromJson(text, QStringLiteral("t.json"), QString(), &error));
    const auto m = QRegularExpression(QStringLiteral("byte (\\d+) of (\\d+)")).match(error.problem);
    QVERIFY2(m.hasMatch(), qPrintable(error.problem));
    QCOMPARE(m.captured(2).toLongLong(), text.size());
    const int offset = m.captured(1).toInt();
    // Qt reports the offset just past the character where parsing stopped: the end of the text.
    QVERIFY2(offset > text.size() - 40 && offset <= text.size() + 1, qPrintable(error.problem));
  }

  void missingFileAndUnknownBuiltinAreNamed() {
    WorldError error;
    QVERIFY(!loadWorld(QStringLiteral("/nonexistent/room.json"), &error));
    QCOMPARE(error.message(), QStringLiteral("/nonexistent/room.json: no such file"));
    QVERIFY(!loadWorld(QStringLiteral("builtin:atlantis"), &error));
    QCOMPARE(error.file, QStringLiteral("builtin:atlantis"));
    QVERIFY2(error.problem.contains(QLatin1String("hallway-l28")), qPrintable(error.problem));
    QVERIFY(!loadWorld(QStringLiteral("builtin:../worlds/hallway-l28"), &error));
  }

  void textureKindNamesMapBothWays() {
    for (TextureKind kind : {TextureKind::Posters, TextureKind::Brick, TextureKind::Wood,
                             TextureKind::Noise, TextureKind::Paint, TextureKind::Carpet,
                             TextureKind::CeilingTiles, TextureKind::Image, TextureKind::Glass}) {
      const QString name = textureKindName(kind);
      QVERIFY(!name.isEmpty());
      QCOMPARE(textureKindFromName(name), std::optional<TextureKind>(kind));
    }
    QCOMPARE(textureKindName(TextureKind::CeilingTiles), QStringLiteral("ceiling-tiles"));
    QVERIFY(!textureKindFromName(u"Posters"));
  }
};

QTEST_GUILESS_MAIN(TestWorldLoader)
#include "tst_world_loader.moc"
