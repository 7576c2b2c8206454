// Tests of the leaflet layout along the annulus: region intervals in order and covering
// the perimeter, heights at the scallop middles and indentations, periodicity, and the
// papillary sides.
#include "fem/valve/leaflet_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/config_errors.hpp"
#include "tests/support/sine_arch_valve.hpp"

namespace valveplan::fem {
namespace {

// Anterior arc 40 mm, posterior 60 mm, default parameters (commissural width 8 mm).
class LeafletLayoutTest : public ::testing::Test {
 protected:
  /// The sine-arch valve's parameters, so the expectations below are derivable by hand.
  MitralValveParameters parameters = test::sine_arch_parameters();
  LeafletLayout layout{40.0, 60.0, parameters};
};

TEST_F(LeafletLayoutTest, RegionsFollowOneAnotherAroundTheAnnulus) {
  const std::vector<LeafletRegion> order{LeafletRegion::commissural_posteromedial,
                                         LeafletRegion::A3,
                                         LeafletRegion::A2,
                                         LeafletRegion::A1,
                                         LeafletRegion::commissural_anterolateral,
                                         LeafletRegion::P1,
                                         LeafletRegion::P2,
                                         LeafletRegion::P3};
  double end = -4.0;  // the posteromedial commissural leaflet starts at -w/2
  for (const LeafletRegion region : order) {
    const auto [start, stop] = layout.interval(region);
    EXPECT_DOUBLE_EQ(start, end) << region_name(region);
    EXPECT_GT(stop, start);
    EXPECT_EQ(layout.region(0.5 * (start + stop)), region);
    EXPECT_EQ(layout.region(start + 1e-9), region);  // half-open [start, stop)
    EXPECT_NE(layout.region(stop + 1e-9), region);
    end = stop;
  }
  EXPECT_DOUBLE_EQ(end, 100.0 - 4.0);
  EXPECT_DOUBLE_EQ(
      layout.interval(LeafletRegion::A2).second - layout.interval(LeafletRegion::A2).first,
      32.0 / 3.0);
  EXPECT_DOUBLE_EQ(
      layout.interval(LeafletRegion::P2).second - layout.interval(LeafletRegion::P2).first,
      0.4 * 52.0);
  EXPECT_EQ(layout.region(-1.0), LeafletRegion::commissural_posteromedial);
  EXPECT_EQ(layout.region(99.0), LeafletRegion::commissural_posteromedial);
  EXPECT_EQ(layout.region(140.0), LeafletRegion::commissural_anterolateral);  // periodic
  EXPECT_EQ(all_leaflet_regions().size(), 8u);
}

TEST_F(LeafletLayoutTest, HeightsPeakAtTheMiddlesAndDipAtTheIndentations) {
  EXPECT_DOUBLE_EQ(layout.height(20.0), 19.0);  // middle of the anterior leaflet
  EXPECT_DOUBLE_EQ(layout.height(0.0), 7.5);    // posteromedial commissure
  EXPECT_DOUBLE_EQ(layout.height(40.0), 7.5);   // anterolateral commissure
  EXPECT_DOUBLE_EQ(layout.height(70.0), 11.5);  // middle of P2 (= middle of the posterior arc)
  const auto p1 = layout.interval(LeafletRegion::P1);
  EXPECT_DOUBLE_EQ(layout.height(0.5 * (p1.first + p1.second)), 10.0);
  // Indentations at the ends of every scallop: the anterior leaflet (A3 start, A1 end),
  // the commissural leaflets, P1, P2, P3; A1-A3 are labels within one scallop.
  for (const LeafletRegion region : all_leaflet_regions()) {
    if (region == LeafletRegion::A2) continue;
    const auto [start, stop] = layout.interval(region);
    if (region != LeafletRegion::A1) {
      EXPECT_NEAR(layout.height(start), 6.0, 1e-6) << region_name(region);
    }
    if (region != LeafletRegion::A3) {
      EXPECT_NEAR(layout.height(stop - 1e-9), 6.0, 1e-3) << region_name(region);
    }
  }
  EXPECT_GT(layout.height(layout.interval(LeafletRegion::A2).first), 17.0);
  for (double s = -10.0; s < 110.0; s += 0.37) {
    EXPECT_GE(layout.height(s), 6.0 - 1e-12);
    EXPECT_LE(layout.height(s), 19.0 + 1e-12);
    EXPECT_NEAR(layout.height(s), layout.height(s + 100.0), 1e-9);
  }
  EXPECT_DOUBLE_EQ(layout.tallest_height(), 19.0);
}

TEST_F(LeafletLayoutTest, PosteriorIndentationsHaveTheirOwnHeight) {
  parameters.posterior_indentation_height = 8.0;
  const LeafletLayout shallow{40.0, 60.0, parameters};
  const auto p1 = shallow.interval(LeafletRegion::P1);
  const auto p2 = shallow.interval(LeafletRegion::P2);
  const auto p3 = shallow.interval(LeafletRegion::P3);
  // The clefts P1/P2 and P2/P3 at 8 mm, approached from both sides (the profile is
  // continuous there); the indentations between leaflets stay at 6 mm.
  for (const double cleft : {p1.second, p2.second}) {
    EXPECT_NEAR(shallow.height(cleft), 8.0, 1e-6);
    EXPECT_NEAR(shallow.height(cleft - 1e-9), 8.0, 1e-3);
  }
  EXPECT_NEAR(shallow.height(p1.first), 6.0, 1e-6);
  EXPECT_NEAR(shallow.height(p3.second - 1e-9), 6.0, 1e-3);
  EXPECT_NEAR(shallow.height(40.0 + 4.0), 6.0, 1e-6);  // anterolateral commissural / P1
  // The peaks are unchanged: P2 at its middle, P1 and P3 at theirs (sin(pi/2) = 1).
  EXPECT_DOUBLE_EQ(shallow.height(70.0), 11.5);
  EXPECT_DOUBLE_EQ(shallow.height(0.5 * (p1.first + p1.second)), 10.0);
  EXPECT_DOUBLE_EQ(shallow.height(0.5 * (p3.first + p3.second)), 10.0);
  // Only the posterior leaflet moves, and only up (its base rises linearly to the clefts).
  for (double s = -10.0; s < 110.0; s += 0.37) {
    const bool posterior = is_posterior(shallow.region(s));
    if (posterior) {
      EXPECT_GE(shallow.height(s), layout.height(s) - 1e-12) << s;
    } else {
      EXPECT_DOUBLE_EQ(shallow.height(s), layout.height(s)) << s;
    }
  }
  // A quarter of the way across P1, whose base runs from 6 mm at its start to 8 mm at the
  // P1/P2 cleft: base 6.5 mm, h = base + (peak - base) sin(pi u) (q = 1 here).
  const double u = 0.25;
  const double base = 6.0 + u * (8.0 - 6.0);
  EXPECT_NEAR(shallow.height(p1.first + u * (p1.second - p1.first)),
              base + (10.0 - base) * std::sin(std::numbers::pi * u), 1e-9);
}

TEST_F(LeafletLayoutTest, PapillarySidesSplitAtTheMiddlesOfA2AndP2) {
  EXPECT_FALSE(layout.anterolateral_side(19.9));
  EXPECT_TRUE(layout.anterolateral_side(20.0));
  EXPECT_TRUE(layout.anterolateral_side(40.0));
  EXPECT_TRUE(layout.anterolateral_side(69.9));
  EXPECT_FALSE(layout.anterolateral_side(70.0));
  EXPECT_FALSE(layout.anterolateral_side(0.0));
}

TEST(LeafletLayout, TooWideCommissuresAreAConfigError) {
  MitralValveParameters parameters;
  parameters.commissural_width = 20.0;
  EXPECT_EQ(test::config_error_key([&] { LeafletLayout(40.0, 60.0, parameters); }),
            "generator.commissural_width");
}

}  // namespace
}  // namespace valveplan::fem
