// Preview control of the ZMP (planning/zmp_preview.hpp): the Riccati solution, the cart-table's ZMP following a
// footstep reference, the CoM coming to rest over the last support, the plant's discretisation against its closed
// form, what the preview buys against a servo without it, and no allocation per step.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "allocation_counter.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/planning/zmp_preview.hpp"

using namespace heeltoe;

namespace {

// A walk's sagittal ZMP reference at T = 5 ms: 1 s on the start support at 0, then `steps` supports 0.1 m apart of
// 0.5 s each, then 2 s on the last one.
std::vector<double> footstep_reference(double t_step, int steps, double length = 0.1) {
  std::vector<double> p;
  const int per_step = static_cast<int>(std::lround(0.5 / t_step));
  p.assign(static_cast<int>(std::lround(1.0 / t_step)), 0.0);
  for (int s = 1; s <= steps; ++s) p.insert(p.end(), per_step, s * length);
  p.insert(p.end(), static_cast<int>(std::lround(2.0 / t_step)), steps * length);
  return p;
}

}  // namespace

TEST_CASE("ZMP preview: the Riccati equation is solved, the ZMP follows the footsteps, the CoM comes to rest over "
          "the last support", "[planning][zmp_preview]") {
  ZmpPreviewParameters params;
  params.com_height = 0.45;
  const ZmpPreview preview(params);
  CHECK(preview.riccati_residual() < 1e-10);
  REQUIRE(preview.preview_steps() == 320);
  // The preview gains fade: 1.6 s ahead the reference weighs under 1 % of the most (Kajita 2003, Fig. 5).
  double peak = 0.0;
  for (double g : preview.preview_gains()) peak = std::max(peak, std::abs(g));
  CHECK(std::abs(preview.preview_gains().back()) < 1e-2 * peak);
  const int steps = 10;
  const std::vector<double> reference = footstep_reference(params.time_step, steps);
  const CartTablePlan plan = plan_cart_table(preview, reference);
  // The ZMP error away from the switches (the middle 60 % of each support) and overall.
  double worst = 0.0, worst_mid = 0.0;
  const int per_step = 100, start = 200;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const double e = std::abs(plan.zmp[k] - reference[k]);
    worst = std::max(worst, e);
    const int in_step = (static_cast<int>(k) - start) % per_step;
    if (static_cast<int>(k) >= start && in_step > 20 && in_step < 80) worst_mid = std::max(worst_mid, e);
  }
  INFO("largest ZMP error " << worst << " m, mid-support " << worst_mid << " m");
  CHECK(worst < 0.5 * 0.1);      // never half a step off: the ZMP jumps 0.1 m at each switch
  CHECK(worst_mid < 0.01);       // within 1 cm of the support's centre in mid-support
  // At the end: the CoM over the last support, at rest (to 1 mm and 1 mm/s).
  const Eigen::Vector3d& last = plan.com.back();
  CHECK(std::abs(last.x() - steps * 0.1) < 1e-3);
  CHECK(std::abs(last.y()) < 1e-3);
  // The CoM moves forward throughout a step a support: 0.1 m per 0.5 s in its middle.
  for (std::size_t k = 1; k < plan.com.size(); ++k) CHECK(plan.com[k].x() >= plan.com[k - 1].x() - 1e-6);
  const int mid = start + 5 * per_step;
  CHECK((plan.com[mid + per_step].x() - plan.com[mid].x()) / 0.5 == Approx(0.2).epsilon(0.02));
}

TEST_CASE("ZMP preview: the sampled cart-table is the exact integral of a piecewise-constant jerk",
          "[planning][zmp_preview]") {
  ZmpPreviewParameters params;
  const ZmpPreview preview(params);
  const std::vector<double> reference = footstep_reference(params.time_step, 3);
  const CartTablePlan plan = plan_cart_table(preview, reference);
  // Between samples the jerk u is constant: c̈ changes by u T, and c, ċ follow their Taylor polynomials exactly.
  const double t = params.time_step;
  for (std::size_t k = 0; k + 1 < plan.com.size(); ++k) {
    const Eigen::Vector3d& x0 = plan.com[k];
    const Eigen::Vector3d& x1 = plan.com[k + 1];
    const double u = (x1.z() - x0.z()) / t;
    CHECK(std::abs(x1.y() - (x0.y() + x0.z() * t + 0.5 * u * t * t)) < 1e-12);
    CHECK(std::abs(x1.x() - (x0.x() + x0.y() * t + 0.5 * x0.z() * t * t + u * t * t * t / 6.0)) < 1e-12);
    // The ZMP is the cart-table's: c − (z_c / g) c̈.
    CHECK(std::abs(plan.zmp[k] - (x0.x() - params.com_height / params.gravity * x0.z())) < 1e-12);
  }
}

TEST_CASE("ZMP preview: without the look-ahead the same servo tracks the footsteps far worse",
          "[planning][zmp_preview]") {
  ZmpPreviewParameters params;
  params.com_height = 0.45;
  const std::vector<double> reference = footstep_reference(params.time_step, 6);
  const auto mean_error = [&](double preview_time) {
    params.preview_time = preview_time;
    const CartTablePlan plan = plan_cart_table(ZmpPreview(params), reference);
    double sum = 0.0;
    for (std::size_t k = 0; k < reference.size(); ++k) sum += std::abs(plan.zmp[k] - reference[k]);
    return sum / reference.size();
  };
  const double with_preview = mean_error(1.6), short_preview = mean_error(params.time_step);
  INFO("mean |ZMP error|: " << with_preview << " m with 1.6 s of preview, " << short_preview << " m with one step");
  CHECK(with_preview < 0.2 * short_preview);
}

TEST_CASE("ZMP preview: bad parameters are named, a step does not allocate", "[planning][zmp_preview][allocations]") {
  ZmpPreviewParameters bad;
  bad.com_height = 0.0;
  CHECK_THROWS_WITH(ZmpPreview(bad), Catch::Contains("com_height"));
  bad = {};
  bad.input_weight = std::nan("");
  CHECK_THROWS_WITH(ZmpPreview(bad), Catch::Contains("input_weight"));
  bad = {};
  bad.preview_time = 0.001;
  CHECK_THROWS_WITH(ZmpPreview(bad), Catch::Contains("preview_time"));
  CHECK_THROWS_AS(plan_cart_table(ZmpPreview({}), {}), ArgumentError);
  REQUIRE(test::AllocationCounter::available());
  const ZmpPreview preview({});
  std::vector<double> reference(preview.preview_steps() + 1, 0.05);
  CartTableState state;
  CHECK(test::allocations_in([&] { preview.step(state, reference.data()); }) == 0);
}
