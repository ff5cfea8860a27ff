// Random corridor buildings with a route through them (docs/world-format.md, "Generated worlds").
#include "hardware/sim/WorldGenerator.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "hardware/sim/GeneratorGeometry.h"
#include "hardware/sim/TextureGenerator.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::sim {

using namespace gen;

namespace {

const std::array<const char*, 16> kPhotos{
    {"aloeL.jpg", "apple.jpg", "baboon.jpg", "blox.jpg", "board.jpg", "box_in_scene.png",
     "building.jpg", "butterfly.jpg", "fruits.jpg", "graf1.png", "HappyFish.jpg", "home.jpg",
     "leuvenA.jpg", "messi5.jpg", "starry_night.jpg", "stuff.jpg"}};

enum class Surface { Side, DeadEnd, Box, Door };

class Builder {
 public:
  Builder(std::uint32_t seed, QString photoFolder)
      : rng_(mixSeed(seed, 0x5EED)), folder_(photoFolder) {
    world_.seed = seed;
  }

  std::optional<World> build(QString* error, GeneratedPlan* planOut);

 private:
  struct Plan {
    int shape = 0;  // index into kShapes
    std::vector<int> dirs;
    std::vector<double> legs_m;     ///< corridor centreline legs, V_k to V_k+1
    std::vector<double> offsets_m;  ///< the route's offset to the right of the centreline per leg
    std::vector<double> stubs_m;    ///< per corner: length of a T's other arm (0: none)
    double h = 1.0;                 ///< half the width
    double back_m = 1.0, endClear_m = 2.0;
    std::vector<Vec2> vertices;
  };
  static constexpr std::array<const char*, 6> kShapes{"straight", "L", "T", "U", "Z", "winding"};

  bool drawPlan(Plan& p);
  std::vector<Rect> corridorRects(const Plan& p) const;
  TextureSpec texture(Surface surface);
  void addWallRun(Vec2 a, Vec2 b, Surface surface, const std::vector<Rect>& corridor);
  void addRoom(int wallIndex, Vec2 outward, const std::vector<Rect>& corridor);
  void addBoxes(const Plan& p);
  void addPeople(const Plan& p);

  Rng rng_;
  QString folder_;
  World world_;
  std::vector<int> posterWalls_;
  std::vector<Rect> rooms_;
  int photoWalls_ = 0;
  QString missingPhoto_;
};

bool Builder::drawPlan(Plan& p) {
  p = {};
  p.shape = rng_.weighted(std::array<double, 6>{0.15, 0.2, 0.15, 0.15, 0.15, 0.2});
  std::vector<int> turns;  // +1 right, -1 left
  const int s = rng_.chance(0.5) ? 1 : -1;
  switch (p.shape) {
    case 0:
      break;
    case 1:
    case 2:
      turns = {s};
      break;
    case 3:
      turns = {s, s};
      break;
    case 4:
      turns = {s, -s};
      break;
    default:
      for (int i = 3 + rng_.index(2); i > 0; --i) turns.push_back(rng_.chance(0.5) ? 1 : -1);
  }
  const int n = int(turns.size());
  const double width = rng_.uniform(1.6, 3.0);
  p.h = 0.5 * width;
  const double total = rng_.uniform(std::max(10.0, 3.0 * (n + 1)), 40.0);
  std::vector<double> weights(size_t(n + 1));
  double sum = 0.0;
  for (double& w : weights) sum += (w = rng_.uniform(0.5, 1.5));
  std::vector<double> route(size_t(n + 1));
  for (size_t i = 0; i < route.size(); ++i) {
    route[i] = total * weights[i] / sum;
    if (route[i] < 2.5) return false;
  }
  p.back_m = rng_.uniform(0.8, 2.0);
  p.endClear_m = rng_.uniform(1.0, 3.0);
  p.dirs.push_back(rng_.index(4));
  for (int t : turns) p.dirs.push_back(p.dirs.back() + t);
  const double maxOffset = std::max(0.0, std::min(0.25, p.h - kRouteClearance_m));
  for (int i = 0; i <= n; ++i) p.offsets_m.push_back(rng_.uniform(-maxOffset, maxOffset));
  p.legs_m = route;
  p.legs_m.front() += p.back_m;
  p.legs_m.back() += p.endClear_m;
  for (int i = 0; i < n; ++i) {
    const bool stub = p.shape == 2 || (p.shape == 5 && rng_.chance(0.25));
    p.stubs_m.push_back(stub ? rng_.uniform(2.0, 5.0) : 0.0);
  }
  p.vertices = {{0.0, 0.0}};
  for (int i = 0; i <= n; ++i) {
    p.vertices.push_back(p.vertices.back() + p.legs_m[size_t(i)] * direction(p.dirs[size_t(i)]));
  }
  // Corridors that are not neighbours must not touch, with room for a wall between them.
  const std::vector<Rect> rects = corridorRects(p);
  for (size_t i = 0; i < rects.size(); ++i) {
    for (size_t j = i + 1; j < rects.size(); ++j) {
      // Legs i and i+1 meet at a corner; a stub (after the legs) meets the two legs of its corner.
      const size_t legs = size_t(n + 1);
      bool neighbours = false;
      if (i < legs && j < legs) neighbours = j == i + 1;
      if (i < legs && j >= legs) neighbours = i == j - legs || i == j - legs + 1;
      if (!neighbours && rects[i].grown(0.3).overlaps(rects[j])) return false;
    }
  }
  return true;
}

std::vector<Rect> Builder::corridorRects(const Plan& p) const {
  std::vector<Rect> rects;
  const int n = int(p.dirs.size()) - 1;
  for (int i = 0; i <= n; ++i) {
    const Vec2 d = direction(p.dirs[size_t(i)]);
    const Vec2 r = direction(p.dirs[size_t(i)] + 1);
    const Vec2 a = p.vertices[size_t(i)] - (i > 0 ? p.h : 0.0) * d;
    const Vec2 b = p.vertices[size_t(i + 1)] + (i < n ? p.h : 0.0) * d;
    rects.push_back(Rect::around(a + p.h * r, b - p.h * r));
  }
  for (int k = 0; k < n; ++k) {
    if (p.stubs_m[size_t(k)] <= 0.0) continue;
    const Vec2 dIn = direction(p.dirs[size_t(k)]);
    const Vec2 dOut = direction(p.dirs[size_t(k + 1)]);
    const Vec2 j = p.vertices[size_t(k + 1)];
    rects.push_back(Rect::around(j - p.h * dOut - p.h * dIn,
                                 j - (p.h + p.stubs_m[size_t(k)]) * dOut + p.h * dIn));
  }
  return rects;
}

TextureSpec Builder::texture(Surface surface) {
  enum Kind { Paint, Wood, Brick, Noise, Glass, Posters, Photo };
  std::array<double, 7> weights{0.22, 0.14, 0.12, 0.10, 0.10, 0.20, 0.12};
  if (surface == Surface::DeadEnd) weights = {0.35, 0.15, 0.10, 0.05, 0.10, 0.15, 0.10};
  if (surface == Surface::Box) weights = {0.25, 0.35, 0.10, 0.20, 0.0, 0.10, 0.0};
  if (surface == Surface::Door) weights = {0.4, 0.6, 0, 0, 0, 0, 0};
  TextureSpec t;
  t.seed = rng_.seed32() % 1000000;
  switch (rng_.weighted(weights)) {
    case Paint:
      t.kind = TextureKind::Paint;
      break;
    case Wood:
      t.kind = TextureKind::Wood;
      break;
    case Brick:
      t.kind = TextureKind::Brick;
      break;
    case Noise:
      t.kind = TextureKind::Noise;
      break;
    case Glass:
      t.kind = TextureKind::Glass;
      break;
    case Posters:
      t.kind = TextureKind::Posters;
      // Repeated posters: the same framed prints again further on.
      if (surface != Surface::Box && !posterWalls_.empty() && rng_.chance(0.35)) {
        t.repeatOfWall = posterWalls_[size_t(rng_.index(int(posterWalls_.size())))];
      }
      break;
    case Photo:
      if (photoWalls_ >= kMaxPhotoWalls) {
        t.kind = TextureKind::Paint;
        break;
      }
      ++photoWalls_;
      t.kind = TextureKind::Image;
      t.seed = 0;
      t.imagePath = QDir(folder_).filePath(QString::fromLatin1(kPhotos[size_t(rng_.index(16))]));
      t.tile_m = rng_.uniform(1.5, 2.6);
      if (!QFileInfo(t.imagePath).isFile()) missingPhoto_ = t.imagePath;
      break;
  }
  return t;
}

void Builder::addWallRun(Vec2 a, Vec2 b, Surface surface, const std::vector<Rect>& corridor) {
  const double total = length(b - a);
  if (total < 0.01) return;
  const Vec2 d = (1.0 / total) * (b - a);
  // The side away from the corridor: the one whose nearby point no corridor holds.
  const Vec2 mid = a + 0.5 * (b - a);
  Vec2 outward{d.z, -d.x};
  const Vec2 probe = mid + 0.2 * outward;
  if (std::any_of(corridor.begin(), corridor.end(),
                  [&](const Rect& r) { return r.contains(probe); })) {
    outward = -1.0 * outward;
  }
  double at = 0.0;
  while (at < total - 1e-9) {
    double len = surface == Surface::DeadEnd ? total : rng_.uniform(2.0, 5.0);
    if (total - (at + len) < 1.0) len = total - at;
    Wall wall;
    wall.from = a + at * d;
    wall.to = a + (at + len) * d;
    wall.height_m = world_.ceiling.height_m;
    wall.texture = texture(surface);
    world_.walls.push_back(wall);
    const int index = int(world_.walls.size()) - 1;
    if (wall.texture.kind == TextureKind::Posters && wall.texture.repeatOfWall < 0) {
      posterWalls_.push_back(index);
    }
    if (surface == Surface::Side && len >= 2.2 && rng_.chance(0.25)) {
      addRoom(index, outward, corridor);
    }
    at += len;
  }
}

void Builder::addRoom(int wallIndex, Vec2 outward, const std::vector<Rect>& corridor) {
  const Wall wall = world_.walls[size_t(wallIndex)];
  const double len = length(wall.to - wall.from);
  const Vec2 d = (1.0 / len) * (wall.to - wall.from);
  Door door;
  door.wall = wallIndex;
  door.width_m = rng_.uniform(0.8, 1.0);
  door.at_m = rng_.uniform(0.3, len - door.width_m - 0.3);
  door.height_m = 2.1;
  const int when = rng_.weighted(std::array<double, 3>{0.4, 0.3, 0.3});
  door.opens_at_s = when == 0 ? -1.0 : when == 1 ? 0.0 : rng_.uniform(20.0, 400.0);
  door.texture = texture(Surface::Door);
  // A room behind it, wider than the door and a few metres deep, touching no corridor.
  const double a0 = std::max(0.0, door.at_m - rng_.uniform(0.3, 1.2));
  const double a1 = std::min(len, door.at_m + door.width_m + rng_.uniform(0.3, 1.2));
  const double depth = rng_.uniform(2.0, 3.5);
  const Vec2 p0 = wall.from + a0 * d, p1 = wall.from + a1 * d;
  const Rect room = Rect::around(p0 + 0.25 * outward, p1 + (depth + 0.25) * outward).grown(0.0);
  for (const Rect& r : corridor) {
    if (r.overlaps(room)) return;
  }
  for (const Rect& r : rooms_) {
    if (r.overlaps(room)) return;
  }
  rooms_.push_back(room);
  world_.doors.push_back(door);
  const Vec2 q0 = p0 + depth * outward, q1 = p1 + depth * outward;
  for (auto [from, to] : {std::pair{p0, q0}, std::pair{q0, q1}, std::pair{q1, p1}}) {
    Wall w;
    w.from = from;
    w.to = to;
    w.height_m = world_.ceiling.height_m;
    w.texture = texture(Surface::Side);
    world_.walls.push_back(w);
  }
  // Sometimes a desk or a cabinet inside, seen through an open door.
  if (rng_.chance(0.5)) {
    Box b;
    const Vec2 c = p0 + 0.5 * (p1 - p0) + (depth - 0.45) * outward;
    b.center = c;
    const bool alongX = std::abs(d.x) > 0.5;
    const double along = std::min(1.2, 0.8 * (a1 - a0));
    b.size_x_m = alongX ? along : 0.6;
    b.size_z_m = alongX ? 0.6 : along;
    b.height_m = rng_.uniform(0.7, 1.8);
    b.texture = texture(Surface::Box);
    world_.boxes.push_back(b);
  }
}

void Builder::addBoxes(const Plan& p) {
  const int n = int(p.dirs.size()) - 1;
  std::vector<Rect> placed;
  for (int i = 0; i <= n; ++i) {
    const Vec2 d = direction(p.dirs[size_t(i)]);
    const Vec2 r = direction(p.dirs[size_t(i)] + 1);
    const double legLen = p.legs_m[size_t(i)];
    for (int k = rng_.index(4); k > 0; --k) {
      const int side = rng_.chance(0.5) ? 1 : -1;
      double depth = rng_.uniform(0.3, 0.6);
      const double along = rng_.uniform(0.5, 1.6);
      // The route passes at offsets_m to the right of the centreline.
      depth = std::min(depth, p.h - side * p.offsets_m[size_t(i)] - kRouteClearance_m);
      if (depth < 0.25) continue;
      const double lo = (i > 0 ? p.h + 0.2 : 0.1) + 0.5 * along;
      const double hi = legLen - (i < n ? p.h + 0.2 : 0.1) - 0.5 * along;
      if (hi <= lo) continue;
      const double s = rng_.uniform(lo, hi);
      Box b;
      b.center = p.vertices[size_t(i)] + s * d + (side * (p.h - 0.5 * depth)) * r;
      const bool alongX = std::abs(d.x) > 0.5;
      b.size_x_m = alongX ? along : depth;
      b.size_z_m = alongX ? depth : along;
      b.height_m = rng_.uniform(0.4, std::min(1.9, world_.ceiling.height_m - 0.1));
      b.texture = texture(Surface::Box);
      const Rect fp = footprint(b);
      if (std::any_of(placed.begin(), placed.end(),
                      [&](const Rect& o) { return o.grown(0.05).overlaps(fp); })) {
        continue;
      }
      placed.push_back(fp);
      world_.boxes.push_back(b);
    }
  }
}

void Builder::addPeople(const Plan& p) {
  const int n = int(p.dirs.size()) - 1;
  for (int k = rng_.index(4); k > 0; --k) {
    Actor a;
    a.texture = {TextureKind::Paint, rng_.seed32() % 1000000, {}, 0.0, -1};
    a.height_m = rng_.uniform(1.55, 1.9);
    if (!rooms_.empty() && rng_.chance(0.3)) {
      // Someone standing in a room, seen through its door.
      const Rect& room = rooms_[size_t(rng_.index(int(rooms_.size())))];
      a.path = {{0.5 * (room.minX + room.maxX), 0.5 * (room.minZ + room.maxZ)}};
      a.speed_mps = 0.0;
      a.start_s = 0.0;
      a.loop = false;
      world_.actors.push_back(a);
      continue;
    }
    // Someone walking up and down a corridor, on the side the route leaves free.
    const int i = rng_.index(n + 1);
    const double o = p.offsets_m[size_t(i)];
    const double lateral = (o > 0 ? -1.0 : 1.0) * (p.h - 0.3);
    if (std::abs(lateral - o) < kPersonClearance_m) continue;
    const Vec2 d = direction(p.dirs[size_t(i)]);
    const Vec2 r = direction(p.dirs[size_t(i)] + 1);
    const double lo = (i > 0 ? p.h + 1.0 : 0.5),
                 hi = p.legs_m[size_t(i)] - (i < n ? p.h + 1.0 : 0.5);
    if (hi - lo < 2.0) continue;
    const double s0 = rng_.uniform(lo, hi - 2.0);
    const double s1 = rng_.uniform(s0 + 2.0, hi);
    const Vec2 base = p.vertices[size_t(i)] + lateral * r;
    a.path = {base + s0 * d, base + s1 * d};
    a.speed_mps = rng_.uniform(0.6, 1.4);
    a.start_s = rng_.uniform(0.0, 120.0);
    a.loop = true;
    world_.actors.push_back(a);
  }
}

std::optional<World> Builder::build(QString* error, GeneratedPlan* planOut) {
  Plan p;
  bool ok = false;
  for (int attempt = 0; attempt < 500 && !ok; ++attempt) ok = drawPlan(p);
  if (!ok) {
    if (error) *error = QStringLiteral("no floor plan fits after 500 draws");
    return std::nullopt;
  }
  const int n = int(p.dirs.size()) - 1;
  const double ceiling = rng_.uniform(2.4, 3.0);
  world_.ceiling.height_m = ceiling;
  const int floorKind = rng_.weighted(std::array<double, 3>{0.5, 0.3, 0.2});
  world_.floor.texture = {floorKind == 0   ? TextureKind::Carpet
                          : floorKind == 1 ? TextureKind::Noise
                                           : TextureKind::Paint,
                          rng_.seed32() % 1000000,
                          {},
                          floorKind == 1 ? rng_.uniform(2.0, 4.0) : 0.0,
                          -1};
  world_.ceiling.texture = {rng_.chance(0.7) ? TextureKind::CeilingTiles : TextureKind::Paint,
                            rng_.seed32() % 1000000,
                            {},
                            0.0,
                            -1};
  // The camera mounts of issue 16: level or tilted, with or without a barrel lens.
  world_.camera.pitch_deg = rng_.chance(0.4) ? 0.0 : rng_.uniform(2.0, 10.0);
  world_.camera.roll_deg = rng_.chance(0.4) ? 0.0 : rng_.uniform(-3.0, 3.0);
  world_.camera.radial_k1 = rng_.chance(0.5) ? 0.0 : rng_.uniform(-0.15, -0.05);

  // The walls: both sides of the centreline with mitred corners, a T's other arm on the outside
  // of its corner, a wall behind the start and a dead end ahead of the final waypoint.
  std::vector<Vec2> left, right;
  for (int k = 0; k <= n + 1; ++k) {
    const Vec2 v = p.vertices[size_t(k)];
    const int qIn = p.dirs[size_t(std::max(0, k - 1))];
    const int qOut = p.dirs[size_t(std::min(n, k))];
    const Vec2 l = p.h * (direction(qIn + 3) + (k > 0 && k <= n ? direction(qOut + 3) : Vec2{}));
    const Vec2 l0 = k == 0 ? p.h * direction(qOut + 3) : l;
    const Vec2 rr = -1.0 * l0;
    const bool corner = k > 0 && k <= n;
    const double stub = corner ? p.stubs_m[size_t(k - 1)] : 0.0;
    if (corner && stub > 0.0) {
      const Vec2 dIn = direction(qIn), dOut = direction(qOut);
      const Vec2 a = v - p.h * dOut - p.h * dIn;
      const Vec2 b = a - stub * dOut;
      const Vec2 c = b + 2.0 * p.h * dIn;
      const bool rightTurn = ((qOut - qIn) % 4 + 4) % 4 == 1;
      std::vector<Vec2>& outer = rightTurn ? left : right;
      std::vector<Vec2>& inner = rightTurn ? right : left;
      outer.insert(outer.end(), {a, b, c});
      inner.push_back(v + (rightTurn ? rr : l0));
    } else {
      left.push_back(v + l0);
      right.push_back(v + rr);
    }
  }
  const std::vector<Rect> corridor = corridorRects(p);
  addWallRun(right.front(), left.front(), Surface::DeadEnd, corridor);
  for (std::vector<Vec2>* side : {&left, &right}) {
    for (size_t i = 1; i < side->size(); ++i) {
      const Vec2 a = (*side)[i - 1], b = (*side)[i];
      addWallRun(a, b, Surface::Side, corridor);
    }
  }
  addWallRun(left.back(), right.back(), Surface::DeadEnd, corridor);

  // The route: along each leg at its offset, turning where two offset lines cross.
  RouteSpec route;
  auto offsetLine = [&](int i) {
    return p.offsets_m[size_t(i)] * direction(p.dirs[size_t(i)] + 1);
  };
  const Vec2 start = p.vertices[0] + p.back_m * direction(p.dirs[0]) + offsetLine(0);
  route.start = {start.x, start.z, 90.0 * ((p.dirs[0] % 4 + 4) % 4)};
  for (int k = 1; k <= n; ++k) {
    route.waypoints.push_back(p.vertices[size_t(k)] + offsetLine(k - 1) + offsetLine(k));
  }
  route.waypoints.push_back(p.vertices[size_t(n + 1)] -
                            p.endClear_m * direction(p.dirs[size_t(n)]) + offsetLine(n));
  world_.route = route;
  addBoxes(p);
  addPeople(p);
  const double g0 = rng_.uniform(0.85, 1.15), g1 = rng_.uniform(0.85, 1.15);
  world_.lighting = {{0.0, g0}, {600.0, g1}};

  if (!missingPhoto_.isEmpty()) {
    if (error) {
      *error = QCoreApplication::translate("WorldGenerator",
                                           "%1: no such photo (scripts/install-deps.sh installs "
                                           "opencv-doc's photos)")
                   .arg(missingPhoto_);
    }
    return std::nullopt;
  }
  GeneratedPlan plan;
  plan.shape = QString::fromLatin1(kShapes[size_t(p.shape)]);
  plan.turns = n;
  plan.routeLength_m = route.length_m();
  plan.width_m = 2.0 * p.h;
  world_.name = QStringLiteral("generated %1 corridor, %2 m, %3 m wide (seed %4)")
                    .arg(plan.shape)
                    .arg(plan.routeLength_m, 0, 'f', 1)
                    .arg(plan.width_m, 0, 'f', 2)
                    .arg(world_.seed);
  if (planOut) *planOut = plan;
  return world_;
}

}  // namespace

QStringList generatorPhotoNames() {
  QStringList names;
  for (const char* p : kPhotos) names << QString::fromLatin1(p);
  return names;
}

std::optional<World> generateWorld(std::uint32_t seed, const WorldGeneratorSettings& settings,
                                   QString* error, GeneratedPlan* plan) {
  Builder builder(seed, settings.photoFolder);
  auto world = builder.build(error, plan);
  if (!world) return std::nullopt;
  // What the generator writes must load: check it as a world file.
  const QByteArray json = QJsonDocument(worldToJson(*world)).toJson(QJsonDocument::Compact);
  WorldError problem;
  auto loaded =
      loadWorldFromJson(json, QStringLiteral("generated:%1").arg(seed), QString(), &problem);
  if (!loaded) {
    if (error) *error = problem.message();
    return std::nullopt;
  }
  loaded->sourcePath = QStringLiteral("generated:%1").arg(seed);
  return loaded;
}

}  // namespace retrace::sim
