#include "modus/core/math.hpp"

#include <catch2/catch.hpp>

#include "modus/core/easing.hpp"
#include "modus/core/hashing.hpp"
#include "modus/core/random.hpp"

using namespace modus;

TEST_CASE("ground poses: relative undoes compose, apply places points as compose does") {
  Random rng(3);
  for (int i = 0; i < 200; ++i) {
    const GroundPose a{10 * rng.uniform() - 5, 10 * rng.uniform() - 5, 6 * rng.uniform() - 3};
    const GroundPose local{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    const GroundPose world = a.compose(local);
    const GroundPose back = a.relative(world);
    CHECK(back.x == Approx(local.x).margin(1e-12));
    CHECK(back.z == Approx(local.z).margin(1e-12));
    CHECK(back.heading == Approx(local.heading).margin(1e-12));
    const Vec3 p = a.apply(Vec3(local.x, 0.7, local.z));
    CHECK(p.x() == Approx(world.x).margin(1e-12));
    CHECK(p.z() == Approx(world.z).margin(1e-12));
    CHECK(p.y() == 0.7);
  }
  CHECK(wrap_angle(3 * kPi) == Approx(kPi));
  CHECK(wrap_angle(-kPi) == Approx(kPi));
  CHECK(wrap_angle(1e3) == Approx(std::remainder(1e3, 2 * kPi)).margin(1e-9));
}

TEST_CASE("easing: smoothstep rises from 0 to 1 with flat ends; fade_out is what it leaves") {
  CHECK(smoothstep(0.0) == 0.0);
  CHECK(smoothstep(1.0) == 1.0);
  CHECK(smoothstep(0.5) == 0.5);
  for (double u = 0.0; u < 1.0; u += 0.01) {
    CHECK(smoothstep(u + 0.01) >= smoothstep(u));
    CHECK(fade_out(u) == Approx(1.0 - smoothstep(u)));
  }
  CHECK((smoothstep(1e-4) - smoothstep(0.0)) / 1e-4 < 1e-3);  // zero slope at the ends
  CHECK(fade_out(1.0) == 0.0);
  CHECK(fade_out(7.0) == 0.0);
}

TEST_CASE("hashing: FNV-1a's steps, byte by byte and word by word, with the basis graph files were made with") {
  const uint64_t basis = 1469598103934665603ULL, prime = 1099511628211ULL;
  CHECK(Fnv1a().value() == basis);
  CHECK(Fnv1a().bytes("a", 1).value() == (basis ^ 'a') * prime);
  CHECK(Fnv1a().bytes("ab", 2).value() == (((basis ^ 'a') * prime) ^ 'b') * prime);
  CHECK(Fnv1a().word(0x1234).value() == (basis ^ 0x1234) * prime);
  CHECK(Fnv1a().word(1).word(2).value() != Fnv1a().word(2).word(1).value());
}
