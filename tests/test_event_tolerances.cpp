// The contact simulator's tolerance policy (hybrid/event_tolerances.hpp): every slack is the event time tolerance
// times its rate scale, the touch velocity is the touch gap per Zeno window, and bad inputs are named.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "heeltoe/core/error.hpp"
#include "heeltoe/hybrid/event_tolerances.hpp"

using namespace heeltoe;

TEST_CASE("the event tolerances are the time tolerance times the rate scales", "[hybrid]") {
  const double weight = 9.81 * 30.0;
  const EventTolerances t = EventTolerances::derive(1e-9, 1e-3, weight);
  // The defaults the walking scenarios have always run with.
  CHECK(t.gap == Approx(1e-8).epsilon(1e-15));
  CHECK(t.velocity == Approx(1e-8).epsilon(1e-15));
  CHECK(t.acceleration == Approx(1e-6).epsilon(1e-15));
  CHECK(t.force == Approx(1e-6 * weight).epsilon(1e-15));
  CHECK(t.force_rate == Approx(1e3 * weight).epsilon(1e-15));
  CHECK(t.touch_gap == t.gap);
  CHECK(t.touch_velocity == Approx(1e-5).epsilon(1e-15));

  // Ten times tighter in time: every slack ten times smaller; a longer Zeno window: a slower touch velocity.
  const EventTolerances tight = EventTolerances::derive(1e-10, 1e-3, weight);
  CHECK(tight.gap == Approx(t.gap / 10).epsilon(1e-15));
  CHECK(tight.velocity == Approx(t.velocity / 10).epsilon(1e-15));
  CHECK(tight.acceleration == Approx(t.acceleration / 10).epsilon(1e-15));
  CHECK(tight.force == Approx(t.force / 10).epsilon(1e-15));
  CHECK(tight.force_rate == t.force_rate);
  const EventTolerances slow = EventTolerances::derive(1e-9, 4e-3, weight);
  CHECK(slow.touch_velocity == Approx(t.touch_velocity / 4).epsilon(1e-15));
}

TEST_CASE("the event tolerances refuse inputs that are not positive and finite, naming them", "[hybrid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(EventTolerances::derive(0.0, 1e-3, 100.0), Catch::Contains("event time tolerance"));
  CHECK_THROWS_WITH(EventTolerances::derive(nan, 1e-3, 100.0), Catch::Contains("event time tolerance"));
  CHECK_THROWS_WITH(EventTolerances::derive(1e-9, -1.0, 100.0), Catch::Contains("Zeno window"));
  CHECK_THROWS_WITH(EventTolerances::derive(1e-9, 1e-3, 0.0), Catch::Contains("weight"));
  CHECK_THROWS_AS(EventTolerances::derive(1e-9, 1e-3, INFINITY), ArgumentError);
}
