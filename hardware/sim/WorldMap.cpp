#include "hardware/sim/WorldMap.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>

#include "hardware/sim/MapGeometry.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::sim {

namespace {

constexpr int kTitle_px = 30;
constexpr int kFooter_px = 34;
constexpr int kMinWidth_px = 420;
const cv::Scalar kBackground{255, 255, 255};
const cv::Scalar kGrid{236, 236, 236};
const cv::Scalar kInk{30, 30, 30};
const cv::Scalar kRoute{200, 90, 0};
const cv::Scalar kStart{0, 0, 220};
const cv::Scalar kDoor{0, 150, 0};
const cv::Scalar kActor{180, 0, 200};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.55;
constexpr double kLegendScale = 0.4;

cv::Scalar kindColour(TextureKind kind) {
  switch (kind) {
    case TextureKind::Posters:
      return {0, 140, 255};
    case TextureKind::Brick:
      return {40, 40, 170};
    case TextureKind::Wood:
      return {40, 100, 150};
    case TextureKind::Noise:
      return {110, 110, 110};
    case TextureKind::Paint:
      return {235, 200, 140};
    case TextureKind::Carpet:
      return {100, 160, 100};
    case TextureKind::CeilingTiles:
      return {190, 190, 190};
    case TextureKind::Image:
      return {170, 60, 160};
    case TextureKind::Glass:
      return {220, 220, 120};
  }
  return kInk;
}

cv::Scalar lighter(const cv::Scalar& c) {
  return {(c[0] + 2 * 255) / 3, (c[1] + 2 * 255) / 3, (c[2] + 2 * 255) / 3};
}

/// Hershey fonts draw ASCII only.
std::string ascii(const QString& text) {
  std::string s;
  for (QChar c : text) s += (c.unicode() >= 32 && c.unicode() < 127) ? char(c.unicode()) : '?';
  return s;
}

MapBounds worldBounds(const World& world) {
  MapBounds b;
  for (const Wall& w : world.walls) {
    b.add(w.from.x, w.from.z);
    b.add(w.to.x, w.to.z);
  }
  for (const Box& box : world.boxes) {
    for (const Vec2& p : boxCorners(box)) b.add(p.x, p.z);
  }
  for (const Actor& a : world.actors) {
    for (const Vec2& p : a.path) b.add(p.x, p.z);
  }
  for (const Marker& m : world.markers) b.add(m.x_m, m.z_m);
  if (world.route) {
    b.add(world.route->start.x_m, world.route->start.z_m);
    for (const Vec2& p : world.route->waypoints) b.add(p.x, p.z);
  }
  if (b.empty) b.add(0, 0);
  b.maxX = std::max(b.maxX, b.minX + 1.0);
  b.maxZ = std::max(b.maxZ, b.minZ + 1.0);
  return b;
}

class MapPainter {
 public:
  MapPainter(const World& world, const WorldMapOptions& options)
      : world_(world), options_(options), bounds_(worldBounds(world)) {
    s_ = options.scale_px_per_m;
    const int plotWidth =
        static_cast<int>(std::ceil((bounds_.maxX - bounds_.minX + 2 * options.margin_m) * s_));
    const int plotHeight =
        static_cast<int>(std::ceil((bounds_.maxZ - bounds_.minZ + 2 * options.margin_m) * s_));
    int baseline = 0;
    const int titleWidth =
        cv::getTextSize(ascii(world.name), kFont, kTitleScale, 1, &baseline).width + 16;
    const int footerWidth = legendWidth() + scaleBarWidth() + 40;
    const int width = std::max({plotWidth, kMinWidth_px, titleWidth, footerWidth});
    size_ = cv::Size(width, plotHeight + kTitle_px + kFooter_px);
    offsetX_px_ = (size_.width - plotWidth) / 2.0;
    plotBottom_px_ = kTitle_px + plotHeight;
    frame_ = {bounds_, options.margin_m, s_, offsetX_px_, double(kTitle_px)};
  }

  cv::Size size() const { return size_; }

  cv::Mat draw() {
    image_ = cv::Mat(size_, CV_8UC3, kBackground);
    drawGrid();
    for (const Box& b : world_.boxes) drawBox(b);
    for (size_t i = 0; i < world_.walls.size(); ++i) drawWall(world_.walls[i]);
    for (const Door& d : world_.doors) drawDoor(d);
    for (const Actor& a : world_.actors) drawActor(a);
    for (const Marker& m : world_.markers) drawMarker(m);
    if (world_.route) drawRoute(*world_.route);
    drawTitle();
    drawScaleBar();
    drawLegend();
    return image_;
  }

 private:
  cv::Point2d px(double x, double z) const {
    const MapPixel p = frame_.toPixel(x, z);
    return {p.x_px, p.y_px};
  }
  cv::Point2d px(const Vec2& p) const { return px(p.x, p.z); }
  static cv::Point ip(const cv::Point2d& p) {
    return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
  }
  int metres(double m, int minimum) const {
    return std::max(minimum, static_cast<int>(std::lround(m * s_)));
  }
  void line(const Vec2& a, const Vec2& b, const cv::Scalar& colour, int thickness) {
    cv::line(image_, ip(px(a)), ip(px(b)), colour, thickness, cv::LINE_AA);
  }
  void text(const std::string& s, cv::Point at, double scale, const cv::Scalar& colour,
            int thickness = 1) {
    cv::putText(image_, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
  }

  void drawGrid() {
    const double step = s_ >= 15 ? 1.0 : 5.0;
    for (double x = std::floor(bounds_.minX - options_.margin_m);
         x <= bounds_.maxX + options_.margin_m; x += step) {
      cv::line(image_, ip(px(x, bounds_.minZ - options_.margin_m)),
               ip(px(x, bounds_.maxZ + options_.margin_m)), kGrid, 1);
    }
    for (double z = std::floor(bounds_.minZ - options_.margin_m);
         z <= bounds_.maxZ + options_.margin_m; z += step) {
      cv::line(image_, ip(px(bounds_.minX - options_.margin_m, z)),
               ip(px(bounds_.maxX + options_.margin_m, z)), kGrid, 1);
    }
  }

  void drawWall(const Wall& w) {
    line(w.from, w.to, kindColour(w.texture.kind), metres(0.1, 2));
    if (w.texture.repeatOfWall >= 0) {
      const Vec2 mid{(w.from.x + w.to.x) / 2, (w.from.z + w.to.z) / 2};
      text("=" + std::to_string(w.texture.repeatOfWall), ip(px(mid)) + cv::Point(4, -4), 0.35,
           kInk);
    }
  }

  void drawDoor(const Door& d) {
    const Wall& w = world_.walls[static_cast<size_t>(d.wall)];
    const double length = std::hypot(w.to.x - w.from.x, w.to.z - w.from.z);
    auto along = [&](double m) {
      const double f = m / length;
      return Vec2{w.from.x + f * (w.to.x - w.from.x), w.from.z + f * (w.to.z - w.from.z)};
    };
    const Vec2 a = along(d.at_m);
    const Vec2 b = along(d.at_m + d.width_m);
    const int thickness = metres(0.16, 3);
    if (d.isOpenAt(options_.time_s)) {
      line(a, b, kBackground, thickness);
      line(a, b, kDoor, 1);
    } else {
      line(a, b, kDoor, thickness);
    }
    if (d.opens_at_s >= 0.0) {
      const Vec2 mid{(a.x + b.x) / 2, (a.z + b.z) / 2};
      text(std::to_string(static_cast<int>(std::lround(d.opens_at_s))) + "s",
           ip(px(mid)) + cv::Point(5, 12), 0.4, kDoor);
    }
  }

  void drawBox(const Box& b) {
    std::vector<cv::Point> polygon;
    for (const Vec2& c : boxCorners(b)) polygon.push_back(ip(px(c)));
    cv::fillConvexPoly(image_, polygon, lighter(kindColour(b.texture.kind)), cv::LINE_AA);
    cv::polylines(image_, polygon, true, kInk, 1, cv::LINE_AA);
  }

  void drawActor(const Actor& a) {
    for (size_t i = 1; i < a.path.size(); ++i) {
      // Dashed: a dash every 0.3 m.
      const Vec2 p = a.path[i - 1];
      const Vec2 q = a.path[i];
      const double length = std::hypot(q.x - p.x, q.z - p.z);
      const int dashes = std::max(1, static_cast<int>(length / 0.3));
      for (int k = 0; k < dashes; k += 2) {
        const double f0 = static_cast<double>(k) / dashes;
        const double f1 = static_cast<double>(k + 1) / dashes;
        line({p.x + f0 * (q.x - p.x), p.z + f0 * (q.z - p.z)},
             {p.x + f1 * (q.x - p.x), p.z + f1 * (q.z - p.z)}, kActor, 1);
      }
    }
    const Vec2 at = a.positionAt(options_.time_s);
    cv::circle(image_, ip(px(at)), metres(a.radius_m, 3), kActor, 2, cv::LINE_AA);
  }

  void drawMarker(const Marker& m) {
    const cv::Point c = ip(px(m.x_m, m.z_m));
    cv::drawMarker(image_, c, kInk, cv::MARKER_CROSS, 8, 1, cv::LINE_AA);
  }

  void drawRoute(const RouteSpec& route) {
    Vec2 last{route.start.x_m, route.start.z_m};
    for (const Vec2& w : route.waypoints) {
      line(last, w, kRoute, 2);
      last = w;
    }
    // The start pose: a dot and an arrow along the heading.
    const double h = route.start.heading_deg * std::numbers::pi / 180.0;
    const Vec2 start{route.start.x_m, route.start.z_m};
    const Vec2 tip{start.x + 0.7 * std::sin(h), start.z + 0.7 * std::cos(h)};
    cv::circle(image_, ip(px(start)), metres(0.1, 4), kStart, cv::FILLED, cv::LINE_AA);
    cv::arrowedLine(image_, ip(px(start)), ip(px(tip)), kStart, 2, cv::LINE_AA, 0, 0.35);
    text("S", ip(px(start)) + cv::Point(-14, 16), 0.45, kStart, 1);
    const int radius = metres(0.1, 4);
    for (size_t i = 0; i < route.waypoints.size(); ++i) {
      const cv::Point c = ip(px(route.waypoints[i]));
      cv::circle(image_, c, radius, kRoute, cv::FILLED, cv::LINE_AA);
      text(std::to_string(i + 1), c + cv::Point(radius + 2, -radius - 2), 0.4, kInk, 1);
    }
  }

  void drawTitle() {
    cv::rectangle(image_, cv::Rect(0, 0, size_.width, kTitle_px), cv::Scalar(245, 245, 245),
                  cv::FILLED);
    text(ascii(world_.name), {8, 20}, kTitleScale, kInk, 1);
  }

  double scaleBar_m() const { return s_ >= 30 ? 1.0 : (s_ >= 12 ? 2.0 : 5.0); }
  int scaleBarWidth() const { return static_cast<int>(std::lround(scaleBar_m() * s_)) + 60; }

  std::set<TextureKind> wallKinds() const {
    std::set<TextureKind> kinds;
    for (const Wall& w : world_.walls) kinds.insert(w.texture.kind);
    return kinds;
  }

  int legendWidth() const {
    int width = 0;
    for (TextureKind kind : wallKinds()) {
      int baseline = 0;
      width +=
          cv::getTextSize(ascii(textureKindName(kind)), kFont, kLegendScale, 1, &baseline).width +
          26;
    }
    return width;
  }

  void drawScaleBar() {
    const double bar_m = scaleBar_m();
    const int y = plotBottom_px_ + 20;
    const int x0 = 10;
    const int x1 = x0 + static_cast<int>(std::lround(bar_m * s_));
    cv::line(image_, {x0, y}, {x1, y}, kInk, 3);
    cv::line(image_, {x0, y - 5}, {x0, y + 5}, kInk, 1);
    cv::line(image_, {x1, y - 5}, {x1, y + 5}, kInk, 1);
    text(std::to_string(static_cast<int>(bar_m)) + " m", {x1 + 6, y + 5}, 0.45, kInk);
  }

  void drawLegend() {
    const std::set<TextureKind> kinds = wallKinds();
    int x = size_.width - 8;
    const int y = plotBottom_px_ + 20;
    for (auto it = kinds.rbegin(); it != kinds.rend(); ++it) {
      const TextureKind kind = *it;
      const std::string label = ascii(textureKindName(kind));
      int baseline = 0;
      const cv::Size size = cv::getTextSize(label, kFont, kLegendScale, 1, &baseline);
      x -= size.width;
      text(label, {x, y + 4}, kLegendScale, kInk);
      x -= 16;
      cv::line(image_, {x, y}, {x + 12, y}, kindColour(kind), 4);
      x -= 10;
    }
  }

  const World& world_;
  WorldMapOptions options_;
  MapBounds bounds_;
  double s_ = 40.0;
  MapFrame frame_;
  cv::Size size_;
  double offsetX_px_ = 0.0;
  int plotBottom_px_ = 0;
  cv::Mat image_;
};

WorldMapOptions clamped(WorldMapOptions options) {
  options.scale_px_per_m =
      std::clamp(options.scale_px_per_m, kMinMapScale_px_per_m, kMaxMapScale_px_per_m);
  options.margin_m = std::clamp(options.margin_m, 0.0, 100.0);
  return options;
}

}  // namespace

cv::Size worldMapSize(const World& world, const WorldMapOptions& options) {
  return MapPainter(world, clamped(options)).size();
}

cv::Mat drawWorldMap(const World& world, const WorldMapOptions& options) {
  MapPainter painter(world, clamped(options));
  const cv::Size size = painter.size();
  if (size.width > kMaxMapSide_px || size.height > kMaxMapSide_px) return {};
  return painter.draw();
}

QByteArray encodePng(const cv::Mat& image) {
  if (image.empty()) return {};
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", image, buffer)) return {};
  return QByteArray(reinterpret_cast<const char*>(buffer.data()),
                    static_cast<qsizetype>(buffer.size()));
}

}  // namespace retrace::sim
