// End-to-end tests of the `valveplan` program (VALVEPLAN_BINARY): bad inputs give exit
// code 2, one message on stderr naming the file and line or the key, and no output
// folder (or an unchanged one); `info` prints the counts; `export` writes a valve in each
// format that reads back; a small run writes its results.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fem/io/restart_reader.hpp"
#include "fem/io/sha256.hpp"
#include "tests/support/text_files.hpp"

namespace valveplan::app {
namespace {

struct ProgramRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A 2 x 2 quad plate in the z = 0 plane, 9 nodes; "edge" is its boundary, "centre" node 5.
const char* const plate_nodes = R"(*NODE
1, 0, 0, 0
2, 1, 0, 0
3, 2, 0, 0
4, 0, 1, 0
5, 1, 1, 0
6, 2, 1, 0
7, 0, 2, 0
8, 1, 2, 0
9, 2, 2, 0
)";
const char* const plate_elements = R"(*ELEMENT, TYPE=S4, ELSET=PLATE
1, 1, 2, 5, 4
2, 2, 3, 6, 5
3, 4, 5, 8, 7
4, 5, 6, 9, 8
*NSET, NSET=edge
1, 2, 3, 4, 6, 7, 8, 9
*NSET, NSET=centre
5
)";

class ProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("valveplan-cli-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
    output_ = folder_ / "out";
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(folder_ / name) << text;
    return folder_ / name;
  }

  /// Runs the program with `arguments`; stdin closed, output captured.
  ProgramRun run(const std::string& arguments) {
    const std::filesystem::path out = folder_ / "stdout.txt", err = folder_ / "stderr.txt";
    const std::string command = std::string(VALVEPLAN_BINARY) + " " + arguments +
                                " < /dev/null > " + out.string() + " 2> " + err.string();
    const int status = std::system(command.c_str());
    ProgramRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = test::read_text_file(out);
    result.err = test::read_text_file(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return result;
  }

  ProgramRun simulate(const std::filesystem::path& scenario) {
    return run("simulate " + scenario.string() + " --out " + output_.string());
  }

  /// A scenario on plate.inp with `extra` appended.
  std::filesystem::path scenario(const std::string& extra) {
    return write("scenario.toml", "mesh = \"plate.inp\"\n" + extra);
  }

  /// Expects exit code 2, exactly one stderr line containing every fragment, no output.
  void expect_bad_input(const ProgramRun& result, const std::vector<std::string>& fragments) {
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(result.err.rfind("valveplan: error: ", 0), 0u) << result.err;
    for (const std::string& fragment : fragments)
      EXPECT_NE(result.err.find(fragment), std::string::npos)
          << "'" << fragment << "' not in " << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_FALSE(std::filesystem::exists(output_)) << "output folder was created";
  }

  std::filesystem::path folder_;
  std::filesystem::path output_;
};

TEST_F(ProgramTest, UnreadableMesh) {
  const ProgramRun result = simulate(scenario(""));  // plate.inp was never written
  expect_bad_input(result, {(folder_ / "plate.inp").string(), "does not exist"});
}

TEST_F(ProgramTest, MissingScenarioFile) {
  expect_bad_input(simulate(folder_ / "absent.toml"), {"absent.toml", "does not exist"});
}

TEST_F(ProgramTest, MalformedMeshLineNamesFileAndLine) {
  write("plate.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, O.5\n");
  expect_bad_input(simulate(scenario("")), {"plate.inp:3:", "'O.5'"});
}

TEST_F(ProgramTest, UnknownKeyNamesTheDottedKey) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  expect_bad_input(simulate(scenario("[material]\nc0_kpa = 200\nc3 = 1\n")),
                   {"'material.c3'", "unknown key", "scenario.toml:4"});
}

TEST_F(ProgramTest, OutOfRangeValueNamesKeyValueAndRange) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  expect_bad_input(simulate(scenario("thickness = -0.2\n")),
                   {"'thickness'", "-0.2", "must be > 0"});
}

TEST_F(ProgramTest, MissingNodeSetIsNamed) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  expect_bad_input(simulate(scenario("[[boundary]]\nnode_set = \"annulus\"\n")),
                   {"boundary[0].node_set", "annulus"});
}

TEST_F(ProgramTest, DegenerateElementIsNamedByItsId) {
  write("plate.inp",
        std::string(plate_nodes) + plate_elements + "*ELEMENT, TYPE=S3\n40, 1, 2, 3\n");
  expect_bad_input(simulate(scenario("")),
                   {"plate.inp:21:", "element 40 is degenerate: zero area"});
}

TEST_F(ProgramTest, InvalidTomlNamesTheLine) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  expect_bad_input(simulate(scenario("[solver\n")), {"scenario.toml:2:", "invalid TOML"});
}

TEST_F(ProgramTest, BadInputLeavesAnExistingOutputFolderUnchanged) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  std::filesystem::create_directories(output_);
  std::ofstream(output_ / "summary.json") << "{\"status\": \"converged\"}\n";
  const ProgramRun result = simulate(scenario("thickness = 0\n"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(test::read_text_file(output_ / "summary.json"), "{\"status\": \"converged\"}\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(output_), {}), 1);
}

TEST_F(ProgramTest, OutputPathThatIsAFileIsBadInput) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  std::ofstream(output_) << "not a folder\n";
  const ProgramRun result = simulate(scenario(""));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("exists and is not a folder"), std::string::npos) << result.err;
  EXPECT_EQ(test::read_text_file(output_), "not a folder\n");
}

TEST_F(ProgramTest, BadCommandLineIsExitCodeTwo) {
  EXPECT_EQ(run("simulate " + write("s.toml", "").string()).exit_code, 2);  // no --out
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("simulate a.toml --out b --quiet --verbose").exit_code, 2);
  const ProgramRun help = run("simulate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json-log"), std::string::npos);
}

TEST_F(ProgramTest, JsonLogReportsTheErrorAsOneJsonRecord) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  const ProgramRun result =
      run("simulate " + scenario("[pressure]\nvalue_kpa = \"high\"\n").string() + " --out " +
          output_.string() + " --json-log");
  EXPECT_EQ(result.exit_code, 2);
  const nlohmann::json record = nlohmann::json::parse(result.err);
  EXPECT_EQ(record["level"], "error");
  EXPECT_EQ(record["kind"], "config");
  EXPECT_EQ(record["key"], "pressure.value_kpa");
  EXPECT_FALSE(std::filesystem::exists(output_));
}

TEST_F(ProgramTest, InfoPrintsCountsAndSets) {
  const std::filesystem::path mesh =
      write("plate.inp", std::string(plate_nodes) + plate_elements +
                             "*ELEMENT, TYPE=T3D2, ELSET=CHORD\n9, 5, 9\n");
  const ProgramRun result = run("info " + mesh.string() + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report["nodes"], 9);
  EXPECT_EQ(report["quads"], 4);
  EXPECT_EQ(report["triangles"], 0);
  EXPECT_EQ(report["springs"], 1);
  EXPECT_EQ(report["node_sets"]["edge"], 8);
  EXPECT_EQ(report["shell_sets"]["PLATE"], 4);
  EXPECT_EQ(report["spring_sets"]["CHORD"], 1);
  const ProgramRun text = run("info " + mesh.string());
  EXPECT_NE(text.out.find("quads:      4"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  edge: 8"), std::string::npos) << text.out;
  const ProgramRun bad = run("info " + (folder_ / "none.vtk").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("none.vtk"), std::string::npos);
  // A scenario: its mesh file, or the valve it generates.
  const ProgramRun plate = run("info " + scenario("").string() + " --json");
  ASSERT_EQ(plate.exit_code, 0) << plate.err;
  EXPECT_EQ(nlohmann::json::parse(plate.out)["quads"], 4);
  const std::filesystem::path valve =
      write("valve.toml", "valve = \"builtin:normal\"\n[generator]\nmesh_size = 2\n");
  const ProgramRun generated = run("info " + valve.string() + " --json");
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const nlohmann::json described = nlohmann::json::parse(generated.out);
  EXPECT_EQ(described["valve"], "builtin:normal");
  EXPECT_GT(described["quads"].get<int>(), 500);
  EXPECT_EQ(described["springs"], 50);
  EXPECT_GT(described["node_sets"]["annulus"].get<int>(), 40);
  const ProgramRun text_valve = run("info " + valve.string());
  EXPECT_NE(text_valve.out.find("valve:      builtin:normal"), std::string::npos) << text_valve.out;
  const ProgramRun bad_key = run(
      "info " + write("bad.toml", "valve = \"builtin:normal\"\n[generator]\nmesh = 1\n").string());
  EXPECT_EQ(bad_key.exit_code, 2);
  EXPECT_NE(bad_key.err.find("generator.mesh"), std::string::npos) << bad_key.err;
}

TEST_F(ProgramTest, MissingMeasuredAnnulusFileIsNamed) {
  const std::filesystem::path file =
      write("valve.toml", "valve = \"builtin:normal\"\n[generator]\nannulus_file = \"loop.csv\"\n");
  expect_bad_input(simulate(file), {(folder_ / "loop.csv").string()});
  write("loop.csv", "x,y,z\n0,0,0\n1,0,0\n1,1,0\n");
  expect_bad_input(simulate(file), {"loop.csv", "at least 8"});
}

// `valveplan export`: each format with its side file, read back by a scenario as the same
// valve (the counts `info` reports); bad inputs write nothing.
TEST_F(ProgramTest, ExportWritesTheValveAndItsSideFile) {
  const std::filesystem::path scenario =
      write("valve.toml", "valve = \"builtin:prolapse\"\n[generator]\nmesh_size = 2\n");
  std::optional<nlohmann::json> first;
  for (const std::string extension : {".feb", ".inp", ".vtk"}) {
    const std::filesystem::path file = folder_ / ("valve" + extension);
    const ProgramRun result = run("export " + scenario.string() + " --out " + file.string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.out, file.string() + "\n" + file.string() + ".toml\n");
    ASSERT_TRUE(std::filesystem::exists(file.string() + ".toml")) << extension;
    const ProgramRun info = run("info " + file.string() + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    nlohmann::json report = nlohmann::json::parse(info.out);
    report.erase("mesh");
    if (!first) first = report;
    EXPECT_EQ(report["nodes"], (*first)["nodes"]) << extension;
    EXPECT_EQ(report["quads"], (*first)["quads"]) << extension;
    EXPECT_EQ(report["springs"], (*first)["springs"]) << extension;
    EXPECT_EQ(report["node_sets"]["annulus"], (*first)["node_sets"]["annulus"]) << extension;
    // The exported valve is a scenario's valve again.
    const std::filesystem::path again =
        write("again.toml", "valve = \"" + file.string() + "\"\nlandmarks = \"" + file.string() +
                                ".toml\"\n[solver]\nmax_iterations = 1\n");
    const ProgramRun reexport =
        run("export " + again.string() + " --out " + (folder_ / "again.vtk").string());
    EXPECT_EQ(reexport.exit_code, 0) << extension << ": " << reexport.err;
  }
  const std::string feb = test::read_text_file(folder_ / "valve.feb");
  EXPECT_NE(feb.find("name=\"marginal_P2\" type=\"nonlinear spring\""), std::string::npos);
  EXPECT_NE(feb.find("type=\"contact potential\""), std::string::npos);

  expect_bad_input(run("export " + scenario.string() + " --out " + (output_ / "v.stl").string()),
                   {"unknown export format '.stl'"});
  const std::filesystem::path compliant =
      write("compliant.toml", "valve = \"builtin:normal\"\n[annulus]\nsupport = \"compliant\"\n");
  // A compliant annulus goes out as springs to fixed ground nodes (febio_anchors.hpp).
  const ProgramRun anchored =
      run("export " + compliant.string() + " --out " + (folder_ / "compliant.feb").string());
  EXPECT_EQ(anchored.exit_code, 0) << anchored.err;
  EXPECT_NE(test::read_text_file(folder_ / "compliant.feb")
                .find("name=\"anchor_annulus\" type=\"linear spring\""),
            std::string::npos);
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  expect_bad_input(
      run("export " + this->scenario("").string() + " --out " + (output_ / "v.feb").string()),
      {"export writes a valve"});
  const ProgramRun unwritable =
      run("export " + scenario.string() + " --out " + (folder_ / "missing" / "v.inp").string());
  EXPECT_EQ(unwritable.exit_code, 3) << unwritable.err;
}

TEST_F(ProgramTest, UnloadedPlateConvergesAndWritesResults) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  const ProgramRun result =
      simulate(scenario("[[boundary]]\nnode_set = \"edge\"\n[output]\nnode_sets = [\"centre\"]\n"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("converged"), std::string::npos) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(output_ / "summary.json"));
  EXPECT_EQ(summary["status"], "converged");
  EXPECT_EQ(summary["steps"].size(), 1u);
  EXPECT_NEAR(summary["max_displacement_mm"]["centre"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(output_ / "result.h5"));
  EXPECT_NE(test::read_text_file(output_ / "result.xdmf").find("result.h5:/steps/0/positions"),
            std::string::npos);
  // Provenance: the files read, each with its SHA-256.
  const nlohmann::json& inputs = summary["inputs"];
  ASSERT_EQ(inputs.size(), 2u) << inputs.dump();
  EXPECT_EQ(inputs[0]["role"], "scenario");
  EXPECT_EQ(inputs[0]["sha256"], fem::sha256_hex(test::read_text_file(folder_ / "scenario.toml")));
  EXPECT_EQ(inputs[1]["role"], "mesh");
  EXPECT_EQ(inputs[1]["path"], (folder_ / "plate.inp").string());
  EXPECT_EQ(inputs[1]["sha256"], fem::sha256_hex(test::read_text_file(folder_ / "plate.inp")));
}

TEST_F(ProgramTest, UnconvergedRunWritesFailedResultsAndExitsOne) {
  // One Newton iteration and no cut-back cannot equilibrate 100 kPa on the plate.
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  const ProgramRun result =
      simulate(scenario("[[boundary]]\nnode_set = \"edge\"\n[pressure]\nvalue_kpa = "
                        "100\n[solver]\nmax_iterations = 1\n"
                        "[[step]]\ninitial_increment = 1\nmin_increment = 1\nmax_increment = 1\n"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("failed to converge"), std::string::npos) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(output_ / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_FALSE(summary["message"].get<std::string>().empty());
  EXPECT_FALSE(summary["steps"][0]["converged"].get<bool>());
  EXPECT_TRUE(summary["max_displacement_mm"]["centre"].is_null());
  EXPECT_TRUE(std::filesystem::exists(output_ / "result.h5"));
  EXPECT_TRUE(std::filesystem::exists(output_ / "result.xdmf"));
}

// `--start`: the earlier run's last state and contact filter (fem/io/restart_reader.hpp).
TEST_F(ProgramTest, AWarmStartGoesOnFromAnEarlierResult) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  const std::filesystem::path pressed =
      scenario("[[boundary]]\nnode_set = \"edge\"\n[pressure]\nvalue_kpa = 10\n");
  const ProgramRun cold = simulate(pressed);
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  const auto summary_in = [](const std::filesystem::path& folder) {
    return nlohmann::json::parse(std::ifstream(folder / "summary.json"));
  };
  ASSERT_GT(summary_in(output_)["newton_iterations"].get<int>(), 0);
  // The result keeps each term's history under the term's name.
  const fem::SimulationStart kept = fem::read_restart(output_ / "result.h5", 9);
  ASSERT_FALSE(kept.history.empty());
  for (const fem::TermHistory& term : kept.history) EXPECT_FALSE(term.term.empty());

  // From the folder or the file: in balance at once, the start recorded among the inputs.
  for (const std::filesystem::path& start : {output_, output_ / "result.h5"}) {
    const std::filesystem::path again = folder_ / "again";
    const ProgramRun warm = run("simulate " + pressed.string() + " --out " + again.string() +
                                " --start " + start.string());
    ASSERT_EQ(warm.exit_code, 0) << warm.err;
    const nlohmann::json summary = summary_in(again);
    EXPECT_EQ(summary["status"], "converged");
    EXPECT_EQ(summary["newton_iterations"].get<int>(), 0);
    bool recorded = false;
    for (const nlohmann::json& input : summary["inputs"])
      recorded = recorded ||
                 (input["role"] == "start" && input["path"] == (output_ / "result.h5").string() &&
                  input["sha256"].get<std::string>().size() == 64);
    EXPECT_TRUE(recorded) << summary["inputs"].dump();
    std::filesystem::remove_all(again);
  }
  // A harder press goes on from there.
  const std::filesystem::path harder = write(
      "harder.toml",
      "mesh = \"plate.inp\"\n[[boundary]]\nnode_set = \"edge\"\n[pressure]\nvalue_kpa = 12\n");
  const ProgramRun more = run("simulate " + harder.string() + " --out " +
                              (folder_ / "harder").string() + " --start " + output_.string());
  ASSERT_EQ(more.exit_code, 0) << more.err;
  EXPECT_GT(summary_in(folder_ / "harder")["newton_iterations"].get<int>(), 0);
  // So does one whose edge the scenario raises: the start's edge is brought there first
  // (a support move, logged), and the run converges with it in place.
  const std::filesystem::path raised =
      write("raised.toml",
            "mesh = \"plate.inp\"\n[[boundary]]\nnode_set = \"edge\"\ndisplacement = [0, 0, 0.05]\n"
            "[pressure]\nvalue_kpa = 10\n");
  const ProgramRun moved =
      run("simulate " + raised.string() + " --out " + (folder_ / "raised").string() + " --start " +
          output_.string() + " --verbose");
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  EXPECT_NE(moved.err.find("support move to 1 of the start's"), std::string::npos) << moved.err;
  EXPECT_EQ(summary_in(folder_ / "raised")["status"], "converged");

  // Refused before anything is written: no result there, another mesh, a failed run.
  const auto refused = [&](const std::filesystem::path& scenario_file,
                           const std::filesystem::path& start, const std::string& fragment) {
    const std::filesystem::path out = folder_ / "refused";
    const ProgramRun bad = run("simulate " + scenario_file.string() + " --out " + out.string() +
                               " --start " + start.string());
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find(fragment), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  };
  refused(pressed, folder_, "cannot be opened");
  const std::filesystem::path inflation =
      std::filesystem::path(VALVEPLAN_SOURCE_DIR) / "examples" / "inflation" / "inflation.toml";
  refused(inflation, output_, "nodes; the scenario's mesh has");
  const ProgramRun failed =
      simulate(scenario("[[boundary]]\nnode_set = \"edge\"\n[pressure]\nvalue_kpa = 100\n[solver]\n"
                        "max_iterations = 1\n[[step]]\ninitial_increment = 1\nmin_increment = 1\n"
                        "max_increment = 1\n"));
  ASSERT_EQ(failed.exit_code, 1) << failed.err;
  refused(pressed, output_, "has no warm start");
}

TEST_F(ProgramTest, QuietRunPrintsNothing) {
  write("plate.inp", std::string(plate_nodes) + plate_elements);
  const ProgramRun result =
      run("simulate " + scenario("[[boundary]]\nnode_set = \"edge\"\n").string() + " --out " +
          output_.string() + " --quiet");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(result.err.empty()) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
}

}  // namespace
}  // namespace valveplan::app
