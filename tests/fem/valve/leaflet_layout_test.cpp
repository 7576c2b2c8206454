// Tests of the leaflet layout along the annulus: region intervals in order and covering
// the perimeter, heights at the scallop middles and indentations, periodicity, and the
// papillary sides.
#include "fem/valve/leaflet_layout.hpp"

#include <gtest/gtest.h>

#include "fem/core/check.hpp"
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
  try {
    LeafletLayout(40.0, 60.0, parameters);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key(), "generator.commissural_width");
  }
}

}  // namespace
}  // namespace valveplan::fem
