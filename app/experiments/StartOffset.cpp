#include "app/experiments/StartOffset.h"

#include <cmath>
#include <numbers>
#include <random>

namespace retrace::sim {

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
/// Uniform in [a, b] from 53 random bits (std::uniform_real_distribution is not specified to
/// give the same numbers on every standard library).
double uniform(std::mt19937_64& g, double a, double b) {
  const double u = double(g() >> 11) / double(1ull << 53);
  return a + (b - a) * u;
}
}  // namespace

Pose2D offsetPose(const Pose2D& w, const StartOffset& o) {
  const double h = w.heading_deg * std::numbers::pi / 180.0;
  // Right of heading h is (cos h, −sin h); forward is (sin h, cos h).
  return Pose2D{w.x_m + o.lateral_m * std::cos(h) - o.behind_m * std::sin(h),
                w.z_m - o.lateral_m * std::sin(h) - o.behind_m * std::cos(h),
                w.heading_deg + o.heading_deg};
}

StartOffset drawStartOffset(const StartOffsetRange& r, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  StartOffset o;
  o.lateral_m = uniform(g, -r.lateral_m, r.lateral_m);
  o.behind_m = uniform(g, r.behind_min_m, r.behind_max_m);
  o.heading_deg = uniform(g, -r.heading_deg, r.heading_deg);
  return o;
}

std::uint64_t trialSeed(std::uint64_t runSeed, std::uint64_t trial) {
  return splitmix64(splitmix64(runSeed) ^ (trial * 0xd1b54a32d192ed03ull));
}

}  // namespace retrace::sim
