#include "modus/world/box.hpp"

#include <catch2/catch.hpp>

#include "modus/core/random.hpp"

using namespace modus;

TEST_CASE("box: the segment distance is the minimum along the segment, exactly") {
  Random rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    Box b;
    b.center_x = rng.uniform() * 2 - 1;
    b.center_z = rng.uniform() * 2 - 1;
    b.half_x = 0.05 + rng.uniform();
    b.half_z = 0.05 + rng.uniform();
    b.height = 0.2 + 2 * rng.uniform();
    b.set_yaw(rng.uniform() * 6.28);
    auto point = [&] { return Vec3(rng.uniform() * 6 - 3, rng.uniform() * 3 - 0.5, rng.uniform() * 6 - 3); };
    const Vec3 a = point(), c = point();
    double sampled = 1e300;
    for (int k = 0; k <= 20000; ++k) sampled = std::min(sampled, b.squared_distance(a + (k / 20000.0) * (c - a)));
    const double exact = segment_box_squared_distance(a, c, b);
    CHECK(exact <= sampled + 1e-12);
    CHECK(std::sqrt(sampled) - std::sqrt(exact) < 1e-3);
    const Vec3 p = point();
    CHECK((b.closest_point(p) - p).squaredNorm() == Approx(b.squared_distance(p)).margin(1e-12));
  }
}
