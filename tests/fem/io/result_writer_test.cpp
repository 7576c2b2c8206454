// Tests of the result writers: result.h5 read back with the HDF5 C API and compared
// value by value, result.xdmf parsed as XML with every referenced dataset checked to
// exist in the h5 file with the declared dimensions, summary.json values, atomic writes.
#include "fem/io/result_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fem/io/atomic_file.hpp"
#include "fem/io/summary_writer.hpp"
#include "tests/support/text_files.hpp"

namespace valveplan::fem {
namespace {

// ---- a minimal XML reader, enough to check the structure of the XDMF file ----

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlElement> children;
  std::vector<const XmlElement*> all(const std::string& child_name) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& child : children)
      if (child.name == child_name) out.push_back(&child);
    return out;
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string text) : text_(std::move(text)) {}

  /// Parses the document; throws std::runtime_error on malformed XML.
  XmlElement document() {
    skip_misc();
    XmlElement root = element();
    skip_misc();
    if (position_ != text_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("XML: " + why + " at offset " + std::to_string(position_));
  }
  bool starts(const std::string& prefix) const {
    return text_.compare(position_, prefix.size(), prefix) == 0;
  }
  void skip_space() {
    while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_])))
      ++position_;
  }
  void skip_past(const std::string& end) {
    const size_t found = text_.find(end, position_);
    if (found == std::string::npos) fail("unterminated " + end);
    position_ = found + end.size();
  }
  void skip_misc() {
    while (true) {
      skip_space();
      if (starts("<?"))
        skip_past("?>");
      else if (starts("<!--"))
        skip_past("-->");
      else if (starts("<!DOCTYPE"))
        skip_past(">");
      else
        return;
    }
  }
  std::string name() {
    const size_t start = position_;
    while (position_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[position_])) || text_[position_] == '_' ||
            text_[position_] == ':' || text_[position_] == '-' || text_[position_] == '.'))
      ++position_;
    if (position_ == start) fail("expected a name");
    return text_.substr(start, position_ - start);
  }
  static std::string unescape(std::string value) {
    const std::vector<std::pair<std::string, std::string>> entities = {
        {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
    for (const auto& [entity, character] : entities)
      for (size_t at = value.find(entity); at != std::string::npos; at = value.find(entity, at + 1))
        value.replace(at, entity.size(), character);
    return value;
  }
  XmlElement element() {
    if (!starts("<")) fail("expected '<'");
    ++position_;
    XmlElement out;
    out.name = name();
    while (true) {
      skip_space();
      if (starts("/>")) {
        position_ += 2;
        return out;
      }
      if (starts(">")) {
        ++position_;
        break;
      }
      const std::string key = name();
      skip_space();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      ++position_;
      skip_space();
      const char quote = text_[position_];
      if (quote != '"' && quote != '\'') fail("expected a quoted value");
      const size_t end = text_.find(quote, position_ + 1);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (!out.attributes.emplace(key, unescape(text_.substr(position_ + 1, end - position_ - 1)))
               .second)
        fail("duplicate attribute " + key);
      position_ = end + 1;
    }
    while (true) {
      if (starts("</")) {
        position_ += 2;
        if (name() != out.name) fail("mismatched closing tag for " + out.name);
        skip_space();
        if (!starts(">")) fail("expected '>'");
        ++position_;
        return out;
      }
      if (starts("<!--")) {
        skip_past("-->");
      } else if (starts("<")) {
        out.children.push_back(element());
      } else if (position_ >= text_.size()) {
        fail("unterminated element " + out.name);
      } else {
        const size_t end = text_.find('<', position_);
        out.text += unescape(text_.substr(position_, end - position_));
        position_ = end == std::string::npos ? text_.size() : end;
      }
    }
  }

  std::string text_;
  size_t position_ = 0;
};

// ---- HDF5 reading helpers ----

/// Owns an open HDF5 file for reading.
class H5File {
 public:
  explicit H5File(const std::filesystem::path& file)
      : id_(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  hid_t id() const { return id_; }

  bool exists(const std::string& path) const {
    // Every link along the path must exist (H5Lexists requires the parents).
    size_t at = 0;
    while ((at = path.find('/', at + 1)) != std::string::npos)
      if (H5Lexists(id_, path.substr(0, at).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0;
  }
  std::vector<hsize_t> dims(const std::string& path) const {
    const hid_t dataset = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(dataset);
    std::vector<hsize_t> out(static_cast<size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, out.data(), nullptr);
    H5Sclose(space);
    H5Dclose(dataset);
    return out;
  }
  template <class T>
  std::vector<T> read(const std::string& path, hid_t type) const {
    size_t count = 1;
    for (hsize_t d : dims(path)) count *= d;
    std::vector<T> out(count);
    const hid_t dataset = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (count > 0) H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Dclose(dataset);
    return out;
  }
  std::string string_attribute(const std::string& path, const std::string& name) const {
    const hid_t attribute =
        H5Aopen_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attribute);
    std::string out(H5Tget_size(type), '\0');
    H5Aread(attribute, type, out.data());
    H5Tclose(type);
    H5Aclose(attribute);
    return out.substr(0, out.find('\0'));
  }
  double double_attribute(const std::string& path, const std::string& name) const {
    const hid_t attribute =
        H5Aopen_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    double value = 0.0;
    H5Aread(attribute, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attribute);
    return value;
  }
  std::string string_dataset(const std::string& path) const {
    const hid_t dataset = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(dataset);
    std::string out(H5Tget_size(type), '\0');
    H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Tclose(type);
    H5Dclose(dataset);
    return out.substr(0, out.find('\0'));
  }

 private:
  hid_t id_;
};

// ---- fixture: a mesh with quads and a triangle interleaved, a spring, two states ----

class ResultWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("valveplan-result-writer-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
    // Nodes 0..5 on a 3 x 2 grid, node 6 below.
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) mesh_.nodes.emplace_back(i, j, 0.0);
    mesh_.nodes.emplace_back(1.0, 0.5, -3.0);
    ShellElement quad_a, triangle, quad_b;
    quad_a.nodes = {0, 1, 4, 3};
    triangle.nodes = {1, 2, 5, -1};
    quad_b.nodes = {1, 5, 4, 1};  // content does not matter to the writer
    mesh_.shells = {quad_a, triangle, quad_b};
    mesh_.springs = {{4, 6}};
    mesh_.node_sets = {{"annulus", {0, 2}}, {"tip/papillary", {6}}};
    mesh_.shell_sets = {{"leaflet=1", {0, 1, 2}}};
    mesh_.spring_sets = {{"chords", {0}}};
    scenario_.source = "case/scenario.toml";
    scenario_.mesh = "case/valve.inp";
    scenario_.steps = {StepSpec{}, StepSpec{}};

    result_.converged = true;
    result_.newton_iterations = 12;
    result_.wall_seconds = 1.25;
    for (int k = 0; k < 2; ++k) {
      StepReport report;
      report.name = k == 0 ? "close" : "hold <&>";
      report.converged = true;
      report.end_time = 1.0 + k;
      report.increments = 4 + k;
      report.newton_iterations = 6;
      report.residual = 1e-10;
      result_.steps.push_back(report);
      VectorXd x = mesh_.reference_positions();
      for (int node = 0; node < mesh_.node_count(); ++node) x[3 * node + 2] += 0.5 * (k + 1) * node;
      result_.positions.push_back(x);
      ElementFields fields;
      fields.first_principal_stress_kpa = {100.0 + k, 200.0 + k, 300.0 + k};
      fields.first_principal_strain = {0.1, 0.2, 0.3};
      fields.contact_fraction = {0.0, 0.25 * k, 1.0};
      fields.contact_pressure_kpa = {0.0, 2.0 + k, 13.0};
      result_.fields.push_back(fields);
    }
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;
  Mesh mesh_;
  Scenario scenario_;
  SimulationResult result_;
  const std::string scenario_text_ = "mesh = \"valve.inp\"\n# provenance check\n";
};

TEST_F(ResultWriterTest, WritesExactlyTheThreeFilesAndNoTemporaries) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder_))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"result.h5", "result.xdmf", "summary.json"}));
}

TEST_F(ResultWriterTest, MeshDatasetsRoundTrip) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  const H5File h5(folder_ / "result.h5");
  ASSERT_GE(h5.id(), 0);
  EXPECT_EQ(h5.dims("/mesh/nodes"), (std::vector<hsize_t>{7, 3}));
  const std::vector<double> nodes = h5.read<double>("/mesh/nodes", H5T_NATIVE_DOUBLE);
  EXPECT_DOUBLE_EQ(nodes[3 * 6 + 2], -3.0);
  EXPECT_DOUBLE_EQ(nodes[3 * 5 + 0], 2.0);
  EXPECT_EQ(h5.dims("/mesh/quads"), (std::vector<hsize_t>{2, 4}));
  EXPECT_EQ(h5.read<int>("/mesh/quads", H5T_NATIVE_INT),
            (std::vector<int>{0, 1, 4, 3, 1, 5, 4, 1}));
  EXPECT_EQ(h5.read<int>("/mesh/triangles", H5T_NATIVE_INT), (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(h5.read<int>("/mesh/springs", H5T_NATIVE_INT), (std::vector<int>{4, 6}));
  EXPECT_EQ(h5.read<int>("/mesh/quad_shells", H5T_NATIVE_INT), (std::vector<int>{0, 2}));
  EXPECT_EQ(h5.read<int>("/mesh/triangle_shells", H5T_NATIVE_INT), (std::vector<int>{1}));
  EXPECT_EQ(h5.read<int>("/mesh/node_sets/annulus", H5T_NATIVE_INT), (std::vector<int>{0, 2}));
  EXPECT_EQ(h5.string_attribute("/mesh/node_sets/tip_papillary", "name"), "tip/papillary");
  EXPECT_EQ(h5.read<int>("/mesh/spring_sets/chords", H5T_NATIVE_INT), (std::vector<int>{0}));
  EXPECT_EQ(h5.string_attribute("/", "status"), "converged");
}

TEST_F(ResultWriterTest, StepDatasetsRoundTripWithFieldsSplitByTopology) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  const H5File h5(folder_ / "result.h5");
  EXPECT_EQ(h5.string_attribute("/steps/1", "name"), "hold <&>");
  EXPECT_DOUBLE_EQ(h5.double_attribute("/steps/1", "time"), 2.0);
  const std::vector<double> displacement =
      h5.read<double>("/steps/1/displacement", H5T_NATIVE_DOUBLE);
  ASSERT_EQ(displacement.size(), 21u);
  for (int node = 0; node < 7; ++node) {
    EXPECT_DOUBLE_EQ(displacement[3 * node + 0], 0.0);
    EXPECT_DOUBLE_EQ(displacement[3 * node + 2], 1.0 * node);
  }
  const std::vector<double> positions = h5.read<double>("/steps/0/positions", H5T_NATIVE_DOUBLE);
  EXPECT_DOUBLE_EQ(positions[3 * 6 + 2], -3.0 + 0.5 * 6);
  EXPECT_EQ(h5.read<double>("/steps/1/quads/first_principal_stress_kpa", H5T_NATIVE_DOUBLE),
            (std::vector<double>{101.0, 301.0}));
  EXPECT_EQ(h5.read<double>("/steps/1/triangles/first_principal_stress_kpa", H5T_NATIVE_DOUBLE),
            (std::vector<double>{201.0}));
  EXPECT_EQ(h5.read<double>("/steps/0/quads/first_principal_strain", H5T_NATIVE_DOUBLE),
            (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(h5.read<double>("/steps/1/quads/contact_fraction", H5T_NATIVE_DOUBLE),
            (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(h5.read<double>("/steps/1/triangles/contact_pressure_kpa", H5T_NATIVE_DOUBLE),
            (std::vector<double>{3.0}));
  EXPECT_EQ(h5.string_dataset("/provenance/scenario"), scenario_text_);
  EXPECT_EQ(h5.string_attribute("/provenance", "mesh_path"), "case/valve.inp");
  // Each input file's SHA-256 beside it; this test's mesh file does not exist.
  EXPECT_EQ(h5.string_attribute("/provenance", "mesh_sha256"), "unreadable");
  EXPECT_FALSE(h5.string_attribute("/provenance", "version").empty());
}

std::string item_first_dimension(const std::string& dimensions) {
  return dimensions.substr(0, dimensions.find(' '));
}

/// Checks the XDMF of `folder` against its h5 file; returns the number of DataItems.
int check_xdmf_against_h5(const std::filesystem::path& folder, int expected_states) {
  const XmlElement root = XmlParser(test::read_text_file(folder / "result.xdmf")).document();
  EXPECT_EQ(root.name, "Xdmf");
  EXPECT_EQ(root.attributes.at("Version"), "3.0");
  const XmlElement& domain = *root.all("Domain").at(0);
  const XmlElement& temporal = *domain.all("Grid").at(0);
  EXPECT_EQ(temporal.attributes.at("CollectionType"), "Temporal");
  const H5File h5(folder / "result.h5");
  int items = 0;
  const auto states = temporal.all("Grid");
  EXPECT_EQ(static_cast<int>(states.size()), expected_states);
  for (const XmlElement* state : states) {
    EXPECT_EQ(state->attributes.at("CollectionType"), "Spatial");
    EXPECT_EQ(state->all("Time").size(), 1u);
    for (const XmlElement* grid : state->all("Grid")) {
      EXPECT_EQ(grid->attributes.at("GridType"), "Uniform");
      const XmlElement& topology = *grid->all("Topology").at(0);
      const XmlElement& geometry = *grid->all("Geometry").at(0);
      EXPECT_EQ(geometry.attributes.at("GeometryType"), "XYZ");
      std::vector<const XmlElement*> data = {topology.all("DataItem").at(0),
                                             geometry.all("DataItem").at(0)};
      for (const XmlElement* attribute : grid->all("Attribute"))
        data.push_back(attribute->all("DataItem").at(0));
      for (const XmlElement* item : data) {
        ++items;
        EXPECT_EQ(item->attributes.at("Format"), "HDF");
        const std::string reference = item->text;
        const size_t colon = reference.find(':');
        EXPECT_NE(colon, std::string::npos) << reference;
        if (colon == std::string::npos) continue;
        EXPECT_EQ(reference.substr(0, colon), "result.h5");
        const std::string path = reference.substr(colon + 1);
        EXPECT_TRUE(h5.exists(path)) << path;
        if (!h5.exists(path)) continue;
        std::ostringstream dims;
        for (hsize_t d : h5.dims(path)) dims << (dims.tellp() > 0 ? " " : "") << d;
        EXPECT_EQ(item->attributes.at("Dimensions"), dims.str()) << path;
      }
      EXPECT_EQ(topology.attributes.at("NumberOfElements"),
                item_first_dimension(topology.all("DataItem").at(0)->attributes.at("Dimensions")));
    }
  }
  return items;
}

TEST_F(ResultWriterTest, XdmfIsWellFormedAndReferencesExistingDatasets) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  // Per state: quads (topology, geometry, displacement, 4 fields: S1, E1, contact
  // fraction and pressure), triangles (same), springs (topology, geometry, displacement).
  EXPECT_EQ(check_xdmf_against_h5(folder_, 2), 2 * (7 + 7 + 3));
}

TEST_F(ResultWriterTest, SummaryHoldsStatusStepsAndDisplacementPerSet) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  std::ifstream input(folder_ / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(input);
  EXPECT_EQ(summary["status"], "converged");
  EXPECT_EQ(summary["newton_iterations"], 12);
  EXPECT_DOUBLE_EQ(summary["wall_seconds"].get<double>(), 1.25);
  ASSERT_EQ(summary["steps"].size(), 2u);
  EXPECT_EQ(summary["steps"][1]["name"], "hold <&>");
  EXPECT_EQ(summary["steps"][1]["increments"], 5);
  EXPECT_DOUBLE_EQ(summary["steps"][1]["end_time"].get<double>(), 2.0);
  // Final state: node k moved by 1.0 * k along z.
  EXPECT_DOUBLE_EQ(summary["max_displacement_mm"]["annulus"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(summary["max_displacement_mm"]["tip/papillary"].get<double>(), 6.0);
  EXPECT_EQ(summary["final_state"]["step"], "hold <&>");
  EXPECT_EQ(summary["mesh_counts"]["quads"], 2);
  EXPECT_EQ(summary["mesh_counts"]["triangles"], 1);
  EXPECT_FALSE(summary["version"].get<std::string>().empty());
}

TEST_F(ResultWriterTest, SummaryCarriesCrossingsSeedCellsAndRegionalContactArea) {
  scenario_.metrics.enabled = true;
  ClinicalMetrics metrics;
  metrics.roa.area_cm2 = 0.25;
  metrics.crossings = {{0, 2}, {1, 2}};
  metrics.roa.seed_cells = 7;
  metrics.contact_regions_cm2 = {{"A2", 0.125}, {"P2", 0.25}};
  result_.metrics = {ClinicalMetrics{}, metrics};
  const nlohmann::json summary = make_summary(scenario_, mesh_, result_, input_files(scenario_));
  EXPECT_EQ(summary["crossing_shell_pairs"], 2);  // the final state's
  EXPECT_DOUBLE_EQ(summary["roa_cm2"].get<double>(), 0.25);
  ASSERT_EQ(summary["metrics"].size(), 2u);
  EXPECT_EQ(summary["metrics"][0]["crossing_shell_pairs"]["count"], 0);
  EXPECT_EQ(summary["metrics"][1]["crossing_shell_pairs"]["count"], 2);
  EXPECT_EQ(summary["metrics"][1]["roa"]["seed_cells"], 7);
  EXPECT_EQ(summary["metrics"][0]["roa"]["seed_cells"], 0);
  EXPECT_EQ(summary["metrics"][1]["contact_area"]["regions_cm2"]["A2"], 0.125);
  EXPECT_EQ(summary["metrics"][1]["contact_area"]["regions_cm2"]["P2"], 0.25);
  EXPECT_TRUE(summary["metrics"][0]["contact_area"]["regions_cm2"].empty());
}

TEST_F(ResultWriterTest, SummaryCarriesTheCoaptationGapWhenComputed) {
  scenario_.metrics.enabled = true;
  ClinicalMetrics metrics;
  metrics.coaptation_gap.cuts.resize(3);
  metrics.coaptation_gap.cuts[1].gap = 2.5;
  metrics.coaptation_gap.cuts[2].gap = 1.0;
  metrics.coaptation_gap.spacing = 0.5;
  metrics.coaptation_gap.area_cm2 = 0.0175;
  metrics.coaptation_gap.open_length = 1.0;
  metrics.coaptation_seconds = 0.25;
  metrics.coaptation_gap.highest_b = 6.5;  // P2 billowing; the anterior side never crossed
  result_.metrics = {ClinicalMetrics{}, metrics};
  const nlohmann::json summary = make_summary(scenario_, mesh_, result_, input_files(scenario_));
  EXPECT_DOUBLE_EQ(summary["coaptation_gap_cm2"].get<double>(), 0.0175);  // the final state's
  const nlohmann::json& gap = summary["metrics"][1]["coaptation_gap"];
  EXPECT_DOUBLE_EQ(gap["area_cm2"].get<double>(), 0.0175);
  EXPECT_DOUBLE_EQ(gap["open_length_mm"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(gap["widest_mm"].get<double>(), 2.5);
  EXPECT_EQ(gap["cuts"], 3);
  EXPECT_DOUBLE_EQ(gap["spacing_mm"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(gap["seconds"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(gap["billow_mm"]["posterior"].get<double>(), 6.5);
  EXPECT_TRUE(gap["billow_mm"]["anterior"].is_null());
  EXPECT_TRUE(summary["metrics"][0]["coaptation_gap"].is_null());  // not computed there
  result_.metrics = {metrics, ClinicalMetrics{}};
  EXPECT_TRUE(make_summary(scenario_, mesh_, result_, input_files(scenario_))["coaptation_gap_cm2"]
                  .is_null());
}

TEST_F(ResultWriterTest, SummaryUsesTheReportedSetsOnly) {
  scenario_.report_node_sets = {"annulus"};
  const nlohmann::json summary = make_summary(scenario_, mesh_, result_, input_files(scenario_));
  EXPECT_EQ(summary["max_displacement_mm"].size(), 1u);
  EXPECT_DOUBLE_EQ(summary["max_displacement_mm"]["annulus"].get<double>(), 2.0);
}

TEST_F(ResultWriterTest, FailedRunWithoutStatesStillWritesAnOpenableResult) {
  result_.converged = false;
  result_.message = "increment below min_increment";
  result_.positions.clear();
  result_.fields.clear();
  result_.steps.resize(1);
  result_.steps[0].converged = false;
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(folder_ / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["message"], "increment below min_increment");
  EXPECT_TRUE(summary["final_state"]["index"].is_null());
  EXPECT_TRUE(summary["max_displacement_mm"]["annulus"].is_null());
  const H5File h5(folder_ / "result.h5");
  EXPECT_EQ(h5.string_attribute("/", "status"), "failed");
  EXPECT_FALSE(h5.exists("/steps/0"));
  EXPECT_EQ(check_xdmf_against_h5(folder_, 1), 3 * 2);  // the reference mesh: 3 grids
}

TEST_F(ResultWriterTest, RewritingReplacesFilesAtomically) {
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  result_.converged = false;
  write_results(folder_, scenario_, scenario_text_, mesh_, result_);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(folder_ / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_), {}), 3);
}

TEST_F(ResultWriterTest, UnwritableFolderIsAnOutputErrorAndLeavesNothing) {
  const std::filesystem::path missing = folder_ / "missing";
  EXPECT_THROW(write_results(missing, scenario_, scenario_text_, mesh_, result_), OutputError);
  EXPECT_FALSE(std::filesystem::exists(missing));
  EXPECT_THROW(write_text_atomically(missing / "a.txt", "x"), OutputError);
}

}  // namespace
}  // namespace valveplan::fem
