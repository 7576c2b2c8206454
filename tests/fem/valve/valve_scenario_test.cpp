// Tests of the valve scenario defaults (fem/valve/valve_scenario.hpp): what a file holding
// only `valve = "builtin:..."` turns into (supports, 100 mmHg, chordae per group, regions),
// the compliant annulus, chord-group overrides, and the checks validate_scenario adds.
#include "fem/valve/valve_scenario.hpp"

#include <gtest/gtest.h>

#include <set>

#include "fem/core/check.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/annulus_csv.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

Scenario valve_scenario(const std::string& text) {
  return parse_scenario("valve = \"builtin:prolapse\"\n[generator]\nmesh_size = 2.0\n" + text,
                        "case.toml");
}

TEST(ValveScenario, TheValveLineAloneGivesTheDefaultClosure) {
  const Scenario given = valve_scenario("");
  const ValveModel valve = load_valve(given);
  EXPECT_EQ(valve.name, "builtin:prolapse");
  const Scenario s = complete_valve_scenario(given, valve);
  validate_scenario(s, valve.mesh);

  ASSERT_EQ(s.boundaries.size(), 2u);
  EXPECT_EQ(s.boundaries[0].node_set, "papillary_tips");
  EXPECT_EQ(s.boundaries[1].node_set, "annulus");
  for (const BoundarySpec& b : s.boundaries)
    EXPECT_EQ(b.components, (std::array<bool, 3>{true, true, true}));
  EXPECT_TRUE(s.anchors.empty());

  ASSERT_TRUE(s.pressure.has_value());
  EXPECT_NEAR(s.pressure->value_kpa, 13.3322, 1e-4);  // 100 mmHg
  EXPECT_EQ(s.pressure->surface, "leaflets");
  EXPECT_FALSE(s.pressure->reverse);  // pushes toward the atrium: closes
  EXPECT_TRUE(s.contact.enabled);
  // Pseudo-transient steps within 0.6 median element edges (0.5 mm at the default mesh).
  EXPECT_DOUBLE_EQ(s.solver.mass_damping, 1e-3);
  ASSERT_TRUE(s.solver.step_trust_radius.has_value());
  EXPECT_DOUBLE_EQ(*s.solver.step_trust_radius, 0.6 * median_shell_edge(valve.mesh));

  // One tension-only entry per chord group, covering every chord once.
  std::set<int> covered;
  for (const SpringSpec& spring : s.springs) {
    EXPECT_EQ(spring.law, "tension-only");
    const bool p2 = spring.spring_set == "marginal_P2" || spring.spring_set == "basal_P2";
    const MitralValveParameters defaults;
    EXPECT_DOUBLE_EQ(spring.slack, p2 ? defaults.prolapse_chord_slack : defaults.chord_slack)
        << spring.spring_set;
    EXPECT_DOUBLE_EQ(spring.stiffness, p2 ? 0.03 : 0.06) << spring.spring_set;
    for (int chord : valve.mesh.spring_sets.at(spring.spring_set))
      EXPECT_TRUE(covered.insert(chord).second) << "chord " << chord << " twice";
  }
  EXPECT_EQ(covered.size(), valve.mesh.springs.size());

  EXPECT_EQ(s.metrics.regions,
            (std::vector<std::string>{"A1", "A2", "A3", "P1", "P2", "P3",
                                      "commissural_anterolateral", "commissural_posteromedial",
                                      "anterior", "posterior"}));
  const ClinicalMetricsOptions options = metrics_options(s, valve.mesh);
  EXPECT_EQ(options.annulus_loop, valve.landmarks.annulus_loop);
  EXPECT_EQ(options.leaflet_shells.size(), valve.mesh.shells.size());
  // The ROA is laid from the atrium the valve frame names, not guessed from the leaflets
  // (a closed valve whose leaflets rise above the annular plane fools the guess).
  EXPECT_LT((options.roa.atrial_direction - valve.landmarks.frame.z_axis()).norm(), 1e-15);
  // The coaptation gap: anterior against posterior and commissural leaflets, commissure to
  // commissure.
  EXPECT_EQ(s.metrics.coaptation_anterior, (std::vector<std::string>{"anterior"}));
  EXPECT_EQ(s.metrics.coaptation_posterior, (std::vector<std::string>{"posterior", "commissural"}));
  EXPECT_EQ(s.metrics.coaptation_line_set, "commissures");
  ASSERT_TRUE(options.coaptation.enabled());
  EXPECT_EQ(options.coaptation.side_a.size() + options.coaptation.side_b.size(),
            valve.mesh.shells.size());
  EXPECT_EQ(std::set<int>({options.coaptation.start_node, options.coaptation.end_node}),
            std::set<int>({valve.landmarks.commissure_anterolateral,
                           valve.landmarks.commissure_posteromedial}));
  EXPECT_DOUBLE_EQ(options.coaptation.spacing, 0.1);
}

TEST(ValveScenario, CompliantAnnulusHangsOnAnchorSprings) {
  const Scenario given = valve_scenario("[annulus]\nsupport = \"compliant\"\nstiffness = 0.15\n");
  const ValveModel valve = load_valve(given);
  const Scenario s = complete_valve_scenario(given, valve);
  ASSERT_EQ(s.boundaries.size(), 1u);
  EXPECT_EQ(s.boundaries[0].node_set, "papillary_tips");
  ASSERT_EQ(s.anchors.size(), 1u);
  EXPECT_EQ(s.anchors[0].node_set, "annulus");
  EXPECT_DOUBLE_EQ(s.anchors[0].stiffness, 0.15);
  // The built model holds the annulus with k per node: at the reference, moving one
  // annulus node by u costs k u^2 / 2 more than the reference.
  validate_scenario(s, valve.mesh);
  ModelBuild build = build_model(s, valve.mesh);
  EXPECT_EQ(build.model->free_count(),
            3 * (valve.mesh.node_count() -
                 static_cast<int>(valve.mesh.node_sets.at("papillary_tips").size())));
}

TEST(ValveScenario, SpringEntriesReplaceWholeChordGroups) {
  const Scenario given =
      valve_scenario("[[springs]]\nspring_set = \"marginal_P2\"\nstiffness = 0.01\n");
  const ValveModel valve = load_valve(given);
  const Scenario s = complete_valve_scenario(given, valve);
  int p2 = 0;
  for (const SpringSpec& spring : s.springs)
    if (spring.spring_set == "marginal_P2") {
      ++p2;
      EXPECT_DOUBLE_EQ(spring.stiffness, 0.01);
      EXPECT_DOUBLE_EQ(spring.slack, 0.0);  // the file's entry, as written
    }
  EXPECT_EQ(p2, 1);
  validate_scenario(s, valve.mesh);

  // "chordae" covers every group: one entry left.
  const Scenario all = complete_valve_scenario(
      valve_scenario("[[springs]]\nspring_set = \"chordae\"\nlaw = \"linear\"\n"), valve);
  ASSERT_EQ(all.springs.size(), 1u);
  EXPECT_EQ(all.springs[0].law, "linear");
}

TEST(ValveScenario, PartOfAChordGroupIsRefused) {
  Scenario given = valve_scenario("[[springs]]\nspring_set = \"part\"\n");
  ValveModel valve = load_valve(given);
  const std::vector<int>& p2 = valve.mesh.spring_sets.at("marginal_P2");
  ASSERT_GE(p2.size(), 2u);
  valve.mesh.spring_sets["part"] = {p2[0]};
  const auto error = test::config_error([&] { complete_valve_scenario(given, valve); });
  ASSERT_TRUE(error) << "expected a ConfigError";
  EXPECT_EQ(error->key(), "springs[0].spring_set");
  EXPECT_NE(std::string(error->what()).find("marginal_P2"), std::string::npos) << error->what();
}

TEST(ValveScenario, ValidationRefusesSpringsCountedTwiceAndMissingMetricSets) {
  const Scenario given = valve_scenario("");
  const ValveModel valve = load_valve(given);
  Scenario twice = complete_valve_scenario(given, valve);
  twice.springs.push_back(twice.springs.front());
  EXPECT_THROW(validate_scenario(twice, valve.mesh), ConfigError);

  Scenario regions = complete_valve_scenario(given, valve);
  regions.metrics.regions.push_back("A4");
  EXPECT_EQ(test::config_error_key([&] { validate_scenario(regions, valve.mesh); }),
            "metrics.regions[10]");

  // The coaptation gap's sets: all three or none, existing, and a line of two nodes.
  auto refused_key = [&](auto&& change) {
    Scenario s = complete_valve_scenario(given, valve);
    change(s.metrics);
    return test::config_error_key([&] { validate_scenario(s, valve.mesh); });
  };
  EXPECT_EQ(refused_key([](MetricsSpec& m) { m.coaptation_line_set.clear(); }),
            "metrics.coaptation_line_set");
  EXPECT_EQ(refused_key([](MetricsSpec& m) { m.coaptation_anterior.clear(); }),
            "metrics.coaptation_anterior");
  EXPECT_EQ(refused_key([](MetricsSpec& m) {
              m.coaptation_posterior = {"P2", "P7"};
            }),
            "metrics.coaptation_posterior[1]");
  EXPECT_EQ(refused_key([](MetricsSpec& m) { m.coaptation_line_set = "annulus"; }),
            "metrics.coaptation_line_set");  // not 2 nodes
  EXPECT_EQ(refused_key([](MetricsSpec& m) {
              m.coaptation_anterior.clear();
              m.coaptation_posterior.clear();
              m.coaptation_line_set.clear();
            }),
            test::no_config_error);  // off: accepted
}

TEST(ValveScenario, UnknownBuiltinNameListsTheKnownOnes) {
  const Scenario given = parse_scenario("valve = \"builtin:bicuspid\"\n", "case.toml");
  const auto error = test::config_error([&] { load_valve(given); });
  ASSERT_TRUE(error) << "expected a ConfigError";
  EXPECT_EQ(error->key(), "valve");
  EXPECT_NE(std::string(error->what()).find("builtin:normal"), std::string::npos);
}

// [generator] annulus_file / papillary_file: the built-in valve generated on the CT
// skeleton of shared/data, a complete closure scenario; a missing file is refused naming it.
TEST(ValveScenario, AMeasuredSkeletonReplacesTheParametricAnnulus) {
  const std::string folder = std::string(VALVEPLAN_SHARED_DATA_DIR) + "/mitral_skeleton_ct/";
  const Scenario given = parse_scenario(
      "valve = \"builtin:dilated\"\n[generator]\n"
      "annulus_file = \"" +
          folder + "annulus_mm.csv\"\npapillary_file = \"" + folder + "papillary_mm.csv\"\n",
      "case.toml");
  const ValveModel valve = load_valve(given);
  EXPECT_EQ(valve.name, "builtin:dilated on " + folder + "annulus_mm.csv");
  const MeasuredValveSkeleton skeleton =
      read_valve_skeleton(folder + "annulus_mm.csv", folder + "papillary_mm.csv");
  const ValveModel expected = builtin_valve("builtin:dilated", {}, skeleton);
  ASSERT_EQ(valve.mesh.node_count(), expected.mesh.node_count());
  for (int i = 0; i < valve.mesh.node_count(); ++i)
    EXPECT_EQ(valve.mesh.nodes[i], expected.mesh.nodes[i]);
  const Scenario s = complete_valve_scenario(given, valve);
  validate_scenario(s, valve.mesh);
  EXPECT_TRUE(s.contact.enabled);
  ASSERT_TRUE(s.pressure.has_value());

  const Scenario missing = parse_scenario(
      "valve = \"builtin:normal\"\n[generator]\nannulus_file = \"no_such_loop.csv\"\n",
      "cases/case.toml");
  try {
    load_valve(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("cases/no_such_loop.csv"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace valveplan::fem
