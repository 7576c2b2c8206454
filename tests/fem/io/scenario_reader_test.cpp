// Tests of the scenario TOML reader: a full example parses to the expected struct, the
// defaults of a minimal file, the mesh path resolution, and one bad file per kind of
// mistake giving a ConfigError that names the full key (and the file and line).
#include "fem/io/scenario_reader.hpp"

#include <gtest/gtest.h>

#include "fem/core/check.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

const char* const full_example = R"(
mesh = "meshes/valve.inp"
thickness = 0.4

[material]
type = "lee-sacks"
c0_kpa = 210
c1_kpa = 3000.5
c2 = 0.25
incompressible = false
bulk_modulus_kpa = 6000
bending = false

[[curve]]
name = "close"
points = [[0, 0], [1, 1], [2, 0]]

[[boundary]]
node_set = "annulus"

[[boundary]]
node_set = "papillary"
fix = ["x", "z"]
displacement = [0.5, 0, -1]
curve = "close"

[pressure]
value_mmhg = 100
surface = "leaflets"
reverse = true
curve = "close"

[[springs]]
spring_set = "marginal"
stiffness = 0.03
slack = 5

[[springs]]
spring_set = "strut"
law = "linear"
stiffness = 0.3

[contact]
surfaces = ["anterior", "posterior"]
self_contact = false
k_c = 2e-4
p = 3
r_in = 0.1
r_out = 0.4
w_tol = 0.5
pairs = "elements"
barrier = false
barrier_distance = 0.05
barrier_stiffness = 0.2

[[step]]
name = "systole"
end_time = 1
initial_increment = 0.05
min_increment = 1e-4
max_increment = 0.25

[[step]]
name = "diastole"
end_time = 2.5
pressure = false
contact = false

[solver]
residual_tolerance = 1e-9
max_iterations = 40
mass_damping = 0.01
held_factor_iterations = 60
step_trust_radius = 0.3
step_control = "energy"

[output]
node_sets = ["annulus", "free_edge"]
)";

TEST(ScenarioReader, FullExampleParsesToTheExpectedStruct) {
  const Scenario s = parse_scenario(full_example, "/cases/a/scenario.toml");
  EXPECT_EQ(s.source, std::filesystem::path("/cases/a/scenario.toml"));
  EXPECT_EQ(s.mesh, std::filesystem::path("/cases/a/meshes/valve.inp"));
  EXPECT_DOUBLE_EQ(s.thickness, 0.4);
  EXPECT_EQ(s.material.type, "lee-sacks");
  EXPECT_DOUBLE_EQ(s.material.c0_kpa, 210.0);
  EXPECT_DOUBLE_EQ(s.material.c1_kpa, 3000.5);
  EXPECT_DOUBLE_EQ(s.material.c2, 0.25);
  EXPECT_FALSE(s.material.incompressible);
  EXPECT_DOUBLE_EQ(s.material.bulk_modulus_kpa, 6000.0);
  EXPECT_FALSE(s.material.bending);

  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].name, "close");
  ASSERT_EQ(s.curves[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.curves[0].points[2][0], 2.0);
  EXPECT_DOUBLE_EQ(s.curves[0].points[2][1], 0.0);

  ASSERT_EQ(s.boundaries.size(), 2u);
  EXPECT_EQ(s.boundaries[0].node_set, "annulus");
  EXPECT_EQ(s.boundaries[0].components, (std::array<bool, 3>{true, true, true}));
  EXPECT_EQ(s.boundaries[0].curve, "");
  EXPECT_EQ(s.boundaries[1].components, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(s.boundaries[1].displacement, (std::array<double, 3>{0.5, 0.0, -1.0}));
  EXPECT_EQ(s.boundaries[1].curve, "close");

  ASSERT_TRUE(s.pressure.has_value());
  EXPECT_NEAR(s.pressure->value_kpa, 13.332236842105263, 1e-12);
  EXPECT_EQ(s.pressure->surface, "leaflets");
  EXPECT_TRUE(s.pressure->reverse);
  EXPECT_EQ(s.pressure->curve, "close");

  ASSERT_EQ(s.springs.size(), 2u);
  EXPECT_EQ(s.springs[0].spring_set, "marginal");
  EXPECT_EQ(s.springs[0].law, "tension-only");
  EXPECT_DOUBLE_EQ(s.springs[0].stiffness, 0.03);
  EXPECT_DOUBLE_EQ(s.springs[0].slack, 5.0);
  EXPECT_EQ(s.springs[1].law, "linear");
  EXPECT_DOUBLE_EQ(s.springs[1].slack, 0.0);

  EXPECT_TRUE(s.contact.enabled);  // a [contact] table turns contact on
  EXPECT_EQ(s.contact.surfaces, (std::vector<std::string>{"anterior", "posterior"}));
  EXPECT_FALSE(s.contact.self_contact);
  EXPECT_DOUBLE_EQ(s.contact.k_c, 2e-4);
  EXPECT_DOUBLE_EQ(s.contact.p, 3.0);
  EXPECT_DOUBLE_EQ(s.contact.r_in, 0.1);
  EXPECT_DOUBLE_EQ(s.contact.r_out, 0.4);
  EXPECT_DOUBLE_EQ(s.contact.w_tol, 0.5);
  EXPECT_EQ(s.contact.pairs, "elements");
  EXPECT_FALSE(s.contact.barrier);
  EXPECT_DOUBLE_EQ(s.contact.barrier_distance, 0.05);
  EXPECT_DOUBLE_EQ(s.contact.barrier_stiffness, 0.2);

  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[0].name, "systole");
  EXPECT_DOUBLE_EQ(s.steps[0].end_time, 1.0);
  EXPECT_DOUBLE_EQ(s.steps[0].initial_increment, 0.05);
  EXPECT_DOUBLE_EQ(s.steps[0].min_increment, 1e-4);
  EXPECT_DOUBLE_EQ(s.steps[0].max_increment, 0.25);
  EXPECT_TRUE(s.steps[0].pressure);
  EXPECT_EQ(s.steps[1].name, "diastole");
  EXPECT_DOUBLE_EQ(s.steps[1].end_time, 2.5);
  EXPECT_DOUBLE_EQ(s.steps[1].initial_increment, 0.1);  // default
  EXPECT_FALSE(s.steps[1].pressure);
  EXPECT_FALSE(s.steps[1].contact);

  EXPECT_DOUBLE_EQ(s.solver.residual_tolerance, 1e-9);
  EXPECT_EQ(s.solver.max_iterations, 40);
  EXPECT_DOUBLE_EQ(s.solver.mass_damping, 0.01);
  EXPECT_EQ(s.solver.held_factor_iterations, 60);
  EXPECT_EQ(s.solver.step_trust_radius, std::optional<double>(0.3));
  EXPECT_EQ(s.solver.step_control, "energy");
  EXPECT_EQ(s.report_node_sets, (std::vector<std::string>{"annulus", "free_edge"}));
}

TEST(ScenarioReader, MinimalFileGetsTheDocumentedDefaults) {
  const Scenario s = parse_scenario("mesh = \"valve.vtk\"\n", "scenario.toml");
  EXPECT_EQ(s.mesh, std::filesystem::path("valve.vtk"));
  EXPECT_DOUBLE_EQ(s.thickness, 0.396);
  EXPECT_EQ(s.material.type, "lee-sacks");
  EXPECT_DOUBLE_EQ(s.material.c1_kpa, 2968.4);
  EXPECT_TRUE(s.material.incompressible);
  EXPECT_TRUE(s.boundaries.empty());
  EXPECT_FALSE(s.pressure.has_value());
  EXPECT_FALSE(s.contact.enabled);
  EXPECT_DOUBLE_EQ(s.contact.k_c, 1.3e-4);
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].name, "step");
  EXPECT_DOUBLE_EQ(s.steps[0].end_time, 1.0);
  EXPECT_EQ(s.solver.max_iterations, 30);
  EXPECT_EQ(s.solver.held_factor_iterations, 40);
  EXPECT_EQ(s.solver.step_control, "residual");
  EXPECT_TRUE(s.report_node_sets.empty());
}

TEST(ScenarioReader, PressureInKpaNeoHookeanAndAbsoluteMeshPath) {
  const Scenario s = parse_scenario(
      "mesh = \"/data/v.inp\"\n[material]\ntype = \"neo-hookean\"\nshear_modulus_kpa = 50\n"
      "[pressure]\nvalue_kpa = -2.5\n[[boundary]]\nnode_set = \"a\"\ndisplacement = [1, 2, 3]\n"
      "[[step]]\n[[step]]\n",
      "rel/s.toml");
  EXPECT_EQ(s.mesh, std::filesystem::path("/data/v.inp"));
  EXPECT_DOUBLE_EQ(s.material.shear_modulus_kpa, 50.0);
  EXPECT_DOUBLE_EQ(s.pressure->value_kpa, -2.5);
  EXPECT_EQ(s.pressure->curve, "ramp");
  EXPECT_EQ(s.boundaries[0].curve, "ramp");  // a displacement ramps in by default
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[1].name, "step2");
  EXPECT_DOUBLE_EQ(s.steps[1].end_time, 2.0);
}

TEST(ScenarioReader, ValveLineAloneSelectsTheDefaultClosure) {
  const Scenario s = parse_scenario("valve = \"builtin:prolapse\"\n", "case/scenario.toml");
  ASSERT_TRUE(s.valve.has_value());
  EXPECT_TRUE(s.valve->builtin);
  EXPECT_EQ(s.valve->source, "builtin:prolapse");
  EXPECT_TRUE(s.mesh.empty());
  EXPECT_EQ(s.valve->annulus, AnnulusSupport::pinned);
  EXPECT_TRUE(s.contact.enabled);
  EXPECT_TRUE(s.metrics.enabled);
  EXPECT_FALSE(s.pressure.has_value());  // filled in by complete_valve_scenario
  EXPECT_DOUBLE_EQ(s.valve->generator.mesh_size, MitralValveParameters{}.mesh_size);
}

TEST(ScenarioReader, MeasuredSkeletonFilesResolveAgainstTheScenario) {
  const Scenario s = parse_scenario(
      "valve = \"builtin:prolapse\"\n[generator]\nannulus_file = \"ct/annulus.csv\"\n"
      "papillary_file = \"/data/papillary.csv\"\nmesh_size = 1.2\n",
      "case/scenario.toml");
  ASSERT_TRUE(s.valve.has_value());
  EXPECT_EQ(s.valve->annulus_file, std::filesystem::path("case/ct/annulus.csv"));
  EXPECT_EQ(s.valve->papillary_file, std::filesystem::path("/data/papillary.csv"));
  EXPECT_DOUBLE_EQ(s.valve->generator.mesh_size, 1.2);
  const Scenario plain = parse_scenario("valve = \"builtin:normal\"\n", "scenario.toml");
  EXPECT_TRUE(plain.valve->annulus_file.empty());
  EXPECT_TRUE(plain.valve->papillary_file.empty());
}

TEST(ScenarioReader, ValveTablesAndAValveFile) {
  const Scenario s = parse_scenario(
      "valve = \"builtin:dilated\"\n[generator]\nmesh_size = 0.8\ndilation_percent = 25\n"
      "circumferential_divisions = 96\n[annulus]\nsupport = \"compliant\"\nstiffness = 0.15\n"
      "[metrics]\npercentile = 90\nregions = [\"A2\", \"P2\"]\natrial_direction = [0, 0, -2]\n"
      "coaptation_anterior = [\"A2\"]\ncoaptation_posterior = [\"P1\", \"P2\"]\n"
      "coaptation_line_set = \"ends\"\ncoaptation_spacing_mm = 0.25\n"
      "[contact]\nenabled = false\n",
      "scenario.toml");
  ASSERT_TRUE(s.valve.has_value());
  EXPECT_DOUBLE_EQ(s.valve->generator.mesh_size, 0.8);
  EXPECT_DOUBLE_EQ(s.valve->generator.dilation_percent, 25.0);
  EXPECT_EQ(s.valve->generator.circumferential_divisions, 96);
  EXPECT_EQ(s.valve->annulus, AnnulusSupport::compliant);
  EXPECT_DOUBLE_EQ(s.valve->annulus_stiffness, 0.15);
  EXPECT_DOUBLE_EQ(s.metrics.percentile, 90.0);
  EXPECT_EQ(s.metrics.regions, (std::vector<std::string>{"A2", "P2"}));
  EXPECT_EQ(s.metrics.atrial_direction, (std::array<double, 3>{0.0, 0.0, -2.0}));
  EXPECT_EQ(s.metrics.coaptation_anterior, (std::vector<std::string>{"A2"}));
  EXPECT_EQ(s.metrics.coaptation_posterior, (std::vector<std::string>{"P1", "P2"}));
  EXPECT_EQ(s.metrics.coaptation_line_set, "ends");
  EXPECT_DOUBLE_EQ(s.metrics.coaptation_spacing, 0.25);
  EXPECT_FALSE(s.contact.enabled);

  const Scenario file = parse_scenario(
      "valve = \"meshes/mitral.vtk\"\nlandmarks = \"meshes/mitral.toml\"\n", "case/s.toml");
  ASSERT_TRUE(file.valve.has_value());
  EXPECT_FALSE(file.valve->builtin);
  EXPECT_EQ(file.mesh, std::filesystem::path("case/meshes/mitral.vtk"));
  EXPECT_EQ(file.valve->landmarks, std::filesystem::path("case/meshes/mitral.toml"));
}

TEST(ScenarioReader, InvalidTomlIsAnInputErrorWithTheLine) {
  try {
    parse_scenario("mesh = \"a.inp\"\nthickness = = 2\n", "bad.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "bad.toml");
    EXPECT_EQ(error.line(), 2);
  }
}

TEST(ScenarioReader, MissingScenarioFileIsAnInputError) {
  EXPECT_THROW(read_scenario("/nonexistent/scenario.toml"), InputError);
}

struct BadScenario {
  std::string label;     ///< gtest name
  std::string body;      ///< appended to 'mesh = "m.inp"' unless it sets mesh itself
  std::string key;       ///< expected ConfigError::key()
  std::string fragment;  ///< expected in what()
};

void PrintTo(const BadScenario& bad, std::ostream* out) { *out << bad.label; }

class BadScenarioTest : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioTest, GivesAConfigErrorNamingTheKey) {
  const BadScenario& bad = GetParam();
  const bool sets_model = bad.body.find("mesh") == 0 || bad.body.find("valve") == 0;
  const std::string text = sets_model ? bad.body : "mesh = \"m.inp\"\n" + bad.body;
  const auto error = test::config_error([&] { parse_scenario(text, "case.toml"); });
  ASSERT_TRUE(error) << "expected a ConfigError for\n" << text;
  EXPECT_EQ(error->key(), bad.key);
  const std::string what = error->what();
  EXPECT_NE(what.find("'" + bad.key + "'"), std::string::npos) << what;
  EXPECT_NE(what.find("case.toml:"), std::string::npos) << what;
  EXPECT_NE(what.find(bad.fragment), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadScenarioTest,
    ::testing::Values(
        BadScenario{"UnknownKeyInTable", "[material]\nc3 = 1\n", "material.c3",
                    "unknown key (case.toml:3)"},
        BadScenario{"UnknownTopLevelKey", "meshes = 1\n", "meshes", "unknown key"},
        BadScenario{"UnknownKeyInArrayOfTables",
                    "[[boundary]]\nnode_set = \"a\"\n[[boundary]]\nnode_set = \"b\"\nfixx = []\n",
                    "boundary[1].fixx", "allowed in [boundary[1]]: node_set, fix"},
        BadScenario{"MissingMesh", "mesh_file = 1\n", "mesh_file", "unknown key"},
        BadScenario{"EmptyMesh", "mesh = \"\"\n", "mesh", "required"},
        BadScenario{"NegativeThickness", "thickness = -0.1\n", "thickness",
                    "value -0.1 is out of range: must be > 0 [mm]"},
        BadScenario{"ThicknessOfWrongType", "thickness = \"thin\"\n", "thickness",
                    "expected a number, got a string \"thin\""},
        BadScenario{"NegativeModulus", "[material]\nc1_kpa = -3\n", "material.c1_kpa",
                    "must be >= 0 [kPa]"},
        BadScenario{"UnknownMaterialType", "[material]\ntype = \"mooney\"\n", "material.type",
                    "unknown material type \"mooney\""},
        BadScenario{"ParameterOfAnotherMaterial",
                    "[material]\ntype = \"neo-hookean\"\nc0_kpa = 1\n", "material.c0_kpa",
                    "not used by material type \"neo-hookean\""},
        BadScenario{"BulkModulusWhenIncompressible", "[material]\nbulk_modulus_kpa = 10\n",
                    "material.bulk_modulus_kpa", "incompressible = true"},
        BadScenario{"RinNotBelowRout", "[contact]\nr_in = 0.5\nr_out = 0.5\n", "contact.r_in",
                    "r_in = 0.5 mm must be < r_out = 0.5 mm"},
        BadScenario{"CurveTimesNotIncreasing",
                    "[[curve]]\nname = \"c\"\npoints = [[0, 0], [1, 1], [1, 2]]\n",
                    "curve[0].points", "curve times not increasing"},
        BadScenario{"CurvePointNotAPair", "[[curve]]\nname = \"c\"\npoints = [[0, 0, 1]]\n",
                    "curve[0].points", "[time, value]"},
        BadScenario{"RampRedefined", "[[curve]]\nname = \"ramp\"\npoints = [[0, 0]]\n",
                    "curve[0].name", "built in"},
        BadScenario{"IncrementsInconsistent", "[[step]]\nmin_increment = 0.2\n",
                    "step[0].min_increment", "step increments inconsistent"},
        BadScenario{"InitialAboveMax", "[[step]]\ninitial_increment = 0.6\n",
                    "step[0].initial_increment", "initial_increment <= max_increment"},
        BadScenario{"StepTimesNotIncreasing", "[[step]]\nend_time = 2\n[[step]]\nend_time = 1.5\n",
                    "step[1].end_time", "must be > 2 (the end of the previous step)"},
        BadScenario{"DuplicateStepName", "[[step]]\nname = \"a\"\n[[step]]\nname = \"a\"\n",
                    "step[1].name", "used twice"},
        BadScenario{"UnknownSpringLaw", "[[springs]]\nlaw = \"bilinear\"\n", "springs[0].law",
                    "unknown spring law \"bilinear\"; allowed: \"tension-only\", \"linear\""},
        BadScenario{"SlackOnLinearSpring", "[[springs]]\nlaw = \"linear\"\nslack = 1\n",
                    "springs[0].slack", "tension-only only"},
        BadScenario{"ZeroStiffness", "[[springs]]\nstiffness = 0\n", "springs[0].stiffness",
                    "must be > 0 [N/mm]"},
        BadScenario{"UnknownComponent", "[[boundary]]\nnode_set = \"a\"\nfix = [\"x\", \"w\"]\n",
                    "boundary[0].fix", "unknown component name \"w\""},
        BadScenario{"DisplacementOfFreeComponent",
                    "[[boundary]]\nnode_set = \"a\"\nfix = [\"x\"]\ndisplacement = [0, 1, 0]\n",
                    "boundary[0].displacement", "not listed in fix"},
        BadScenario{"BoundaryWithoutNodeSet", "[[boundary]]\nfix = [\"x\"]\n",
                    "boundary[0].node_set", "required"},
        BadScenario{"UnknownCurve", "[[boundary]]\nnode_set = \"a\"\ncurve = \"pulse\"\n",
                    "boundary[0].curve", "unknown curve \"pulse\""},
        BadScenario{"BothPressureUnits", "[pressure]\nvalue_kpa = 1\nvalue_mmhg = 7.5\n",
                    "pressure.value_mmhg", "not both"},
        BadScenario{"PressureWithoutValue", "[pressure]\nsurface = \"a\"\n", "pressure.value_kpa",
                    "required"},
        BadScenario{"TableInsteadOfArrayOfTables", "[boundary]\nnode_set = \"a\"\n", "boundary",
                    "an array of tables"},
        BadScenario{"IterationsNotAnInteger", "[solver]\nmax_iterations = 2.5\n",
                    "solver.max_iterations", "expected an integer"},
        BadScenario{"ZeroIterations", "[solver]\nmax_iterations = 0\n", "solver.max_iterations",
                    "must be in [1, 10000]"},
        BadScenario{"NegativeHeldFactorIterations", "[solver]\nheld_factor_iterations = -1\n",
                    "solver.held_factor_iterations", "must be in [0, 1000]"},
        BadScenario{"UnknownStepControl", "[solver]\nstep_control = \"newton\"\n",
                    "solver.step_control", "is not \"residual\" or \"energy\""},
        BadScenario{"WrongBooleanType", "[material]\nbending = 1\n", "material.bending",
                    "expected a boolean"},
        BadScenario{"WtolOutOfRange", "[contact]\nw_tol = 1.5\n", "contact.w_tol", "in [0, 1]"},
        BadScenario{"UnknownPairSelection", "[contact]\npairs = \"nodes\"\n", "contact.pairs",
                    "is not \"points\" or \"elements\""},
        BadScenario{"BarrierDistanceZero", "[contact]\nbarrier_distance = 0\n",
                    "contact.barrier_distance", "> 0"},
        BadScenario{"BarrierStiffnessNegative", "[contact]\nbarrier_stiffness = -1\n",
                    "contact.barrier_stiffness", "> 0"},
        BadScenario{"OutputSetListedTwice", "[output]\nnode_sets = [\"a\", \"a\"]\n",
                    "output.node_sets", "listed twice"},
        BadScenario{"MeshAndValve", "mesh = \"m.inp\"\nvalve = \"builtin:normal\"\n", "valve",
                    "not both"},
        BadScenario{"EmptyValve", "valve = \"\"\n", "valve", "must name a built-in valve"},
        BadScenario{"GeneratorWithoutValve", "[generator]\nmesh_size = 1\n", "generator",
                    "without valve"},
        BadScenario{"UnknownGeneratorKey", "valve = \"builtin:normal\"\n[generator]\nmesh = 1\n",
                    "generator.mesh", "unknown key"},
        BadScenario{"GeneratorValueOutOfRange",
                    "valve = \"builtin:normal\"\n[generator]\nanterior_height = -3\n",
                    "generator.anterior_height", "must be"},
        BadScenario{"PapillaryFileWithoutAnnulusFile",
                    "valve = \"builtin:normal\"\n[generator]\npapillary_file = \"p.csv\"\n",
                    "generator.papillary_file", "needs annulus_file"},
        BadScenario{"EmptyAnnulusFile",
                    "valve = \"builtin:normal\"\n[generator]\nannulus_file = \"\"\n",
                    "generator.annulus_file", "must name a CSV file"},
        BadScenario{"AnnulusFileNotAString",
                    "valve = \"builtin:normal\"\n[generator]\nannulus_file = 3\n",
                    "generator.annulus_file", "expected a string"},
        BadScenario{"GeneratorForAValveFile", "valve = \"valve.vtk\"\n[generator]\nmesh_size = 1\n",
                    "generator", "only for built-in valves"},
        BadScenario{"LandmarksForABuiltinValve",
                    "valve = \"builtin:normal\"\nlandmarks = \"l.toml\"\n", "landmarks",
                    "not used by a built-in valve"},
        BadScenario{"UnknownAnnulusSupport",
                    "valve = \"builtin:normal\"\n[annulus]\nsupport = \"floating\"\n",
                    "annulus.support", "unknown annulus support \"floating\""},
        BadScenario{"StiffnessOfAPinnedAnnulus",
                    "valve = \"builtin:normal\"\n[annulus]\nstiffness = 0.3\n", "annulus.stiffness",
                    "support = \"compliant\""},
        BadScenario{"PercentileOutOfRange", "[metrics]\npercentile = 101\n", "metrics.percentile",
                    "in [0, 100]"},
        BadScenario{"CoaptationSpacingZero", "[metrics]\ncoaptation_spacing_mm = 0\n",
                    "metrics.coaptation_spacing_mm", "> 0"},
        BadScenario{"AtrialDirectionOfTwoNumbers", "[metrics]\natrial_direction = [0, 1]\n",
                    "metrics.atrial_direction", "expected 3 numbers"},
        BadScenario{"AtrialDirectionZero", "[metrics]\natrial_direction = [0, 0, 0]\n",
                    "metrics.atrial_direction", "not all zero"},
        BadScenario{"AnchorWithoutNodeSet", "[[anchor]]\nstiffness = 1\n", "anchor[0].node_set",
                    "required"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) { return param_info.param.label; });

}  // namespace
}  // namespace valveplan::fem
