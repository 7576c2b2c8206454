// HDF5 result file and the output folder (see the header).
#include "fem/io/result_writer.hpp"

#include "fem/io/atomic_file.hpp"
#include "fem/io/hdf5_writer.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/result_layout.hpp"
#include "fem/io/summary_writer.hpp"
#include "fem/io/xdmf_writer.hpp"

namespace valveplan::fem {
namespace {

std::string dataset_name(const std::string& set_name) {
  std::string name = set_name;
  for (char& c : name)
    if (c == '/') c = '_';
  if (name.empty() || name == "." || name == "..") name = "_" + name;
  return name;
}

void write_sets(Hdf5Writer& h5, const std::string& group,
                const std::map<std::string, std::vector<int>>& sets) {
  h5.create_group(group);
  for (const auto& [name, members] : sets) {
    const std::string path = group + "/" + dataset_name(name);
    h5.write_integers(path, members.data(), members.size(), 0);
    h5.set_attribute(path, "name", name);
  }
}

void write_mesh(Hdf5Writer& h5, const Mesh& mesh, const ResultLayout& layout) {
  h5.create_group("/mesh");
  std::vector<double> nodes;
  for (const Vec3& node : mesh.nodes) nodes.insert(nodes.end(), {node.x(), node.y(), node.z()});
  h5.write_doubles(result_paths::nodes, nodes.data(), mesh.nodes.size(), 3);
  std::vector<int> quads, triangles, springs;
  for (int e : layout.quad_shells)
    quads.insert(quads.end(), mesh.shells[e].nodes.begin(), mesh.shells[e].nodes.end());
  for (int e : layout.triangle_shells)
    triangles.insert(triangles.end(), mesh.shells[e].nodes.begin(),
                     mesh.shells[e].nodes.begin() + 3);
  for (const auto& spring : mesh.springs)
    springs.insert(springs.end(), spring.begin(), spring.end());
  h5.write_integers(result_paths::quads, quads.data(), layout.quad_shells.size(), 4);
  h5.write_integers(result_paths::triangles, triangles.data(), layout.triangle_shells.size(), 3);
  h5.write_integers(result_paths::springs, springs.data(), mesh.springs.size(), 2);
  h5.write_integers(result_paths::quad_shells, layout.quad_shells.data(), layout.quad_shells.size(),
                    0);
  h5.write_integers(result_paths::triangle_shells, layout.triangle_shells.data(),
                    layout.triangle_shells.size(), 0);
  write_sets(h5, "/mesh/node_sets", mesh.node_sets);
  write_sets(h5, "/mesh/shell_sets", mesh.shell_sets);
  write_sets(h5, "/mesh/spring_sets", mesh.spring_sets);
}

void write_element_field(Hdf5Writer& h5, const std::string& step, const std::string& name,
                         const std::vector<double>& values, const ResultLayout& layout) {
  const std::vector<double> quads = select_elements(values, layout.quad_shells);
  const std::vector<double> triangles = select_elements(values, layout.triangle_shells);
  h5.write_doubles(step + "/quads/" + name, quads.data(), quads.size(), 0);
  h5.write_doubles(step + "/triangles/" + name, triangles.data(), triangles.size(), 0);
}

void write_states(Hdf5Writer& h5, const Mesh& mesh, const SimulationResult& result,
                  const ResultLayout& layout) {
  h5.create_group("/steps");
  h5.set_attribute("/steps", "count", static_cast<long long>(layout.state_count));
  const VectorXd reference = mesh.reference_positions();
  for (int k = 0; k < layout.state_count; ++k) {
    const std::string step = result_paths::step(k);
    h5.create_group(step);
    h5.set_attribute(step, "name", layout.state_names[k]);
    h5.set_attribute(step, "time", layout.state_times[k]);
    const bool converged =
        k < static_cast<int>(result.steps.size()) ? result.steps[k].converged : true;
    h5.set_attribute(step, "converged", static_cast<long long>(converged));
    const VectorXd& positions = result.positions[k];
    const VectorXd displacement = positions - reference;
    h5.write_doubles(step + "/positions", positions.data(), mesh.nodes.size(), 3);
    h5.write_doubles(step + "/displacement", displacement.data(), mesh.nodes.size(), 3);
    if (!layout.has_fields[k]) continue;
    h5.create_group(step + "/quads");
    h5.create_group(step + "/triangles");
    const ElementFields& fields = result.fields[k];
    for (size_t i = 0; i < element_field_names.size(); ++i)
      write_element_field(h5, step, element_field_names[i], element_field_values(fields, i),
                          layout);
  }
}

// The terms' history of the last state (SimulationResult::history), when the run converged.
void write_restart(Hdf5Writer& h5, const SimulationResult& result, const ResultLayout& layout) {
  if (!result.converged || result.history.empty() || layout.state_count == 0) return;
  h5.create_group(result_paths::restart);
  h5.set_attribute(result_paths::restart, "state", static_cast<long long>(layout.state_count - 1));
  h5.set_attribute(result_paths::restart, "terms", static_cast<long long>(result.history.size()));
  for (int k = 0; k < static_cast<int>(result.history.size()); ++k) {
    const TermHistory& term = result.history[k];
    const std::string group = result_paths::restart_term(k);
    h5.create_group(group);
    h5.set_attribute(group, "term", term.term);
    h5.write_doubles(group + "/reals", term.reals.data(), term.reals.size(), 0);
    h5.write_integers(group + "/integers", term.integers.data(), term.integers.size(), 0);
  }
}

void write_provenance(Hdf5Writer& h5, const Scenario& scenario, std::string_view scenario_text,
                      const std::vector<InputFile>& inputs) {
  h5.create_group("/provenance");
  h5.write_string("/provenance/scenario", scenario_text);
  h5.set_attribute("/provenance", "version", program_version());
  h5.set_attribute("/provenance", "git_hash", program_git_hash());
  h5.set_attribute("/provenance", "created", utc_timestamp());
  h5.set_attribute("/provenance", "scenario_path", scenario.source.string());
  h5.set_attribute("/provenance", "mesh_path", scenario.mesh.string());
  for (const InputFile& file : inputs) {  // scenario_path, mesh_path above
    if (file.role != "scenario" && file.role != "mesh")
      h5.set_attribute("/provenance", file.role + "_path", file.path.string());
    h5.set_attribute("/provenance", file.role + "_sha256", file.sha256);
  }
}

// write_result_hdf5 with the layout given (write_results builds it once for both files).
void write_result_hdf5_in(const std::filesystem::path& file, const Scenario& scenario,
                          std::string_view scenario_text, const Mesh& mesh,
                          const SimulationResult& result, const std::vector<InputFile>& inputs,
                          const ResultLayout& layout) {
  const std::filesystem::path temporary = temporary_path_for(file);
  try {
    Hdf5Writer h5(temporary);
    h5.set_attribute("/", "status", result.converged ? "converged" : "failed");
    h5.set_attribute("/", "version", program_version());
    write_mesh(h5, mesh, layout);
    write_states(h5, mesh, result, layout);
    write_restart(h5, result, layout);
    write_provenance(h5, scenario, scenario_text, inputs);
    h5.close();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  commit_temporary(temporary, file);
}

}  // namespace

void write_result_hdf5(const std::filesystem::path& file, const Scenario& scenario,
                       std::string_view scenario_text, const Mesh& mesh,
                       const SimulationResult& result, const std::vector<InputFile>& inputs) {
  write_result_hdf5_in(file, scenario, scenario_text, mesh, result, inputs,
                       make_result_layout(scenario, mesh, result));
}

void write_results(const std::filesystem::path& directory, const Scenario& scenario,
                   std::string_view scenario_text, const Mesh& mesh, const SimulationResult& result,
                   const std::vector<InputFile>& extra_inputs) {
  std::vector<InputFile> inputs = input_files(scenario);
  inputs.insert(inputs.end(), extra_inputs.begin(), extra_inputs.end());
  const ResultLayout layout = make_result_layout(scenario, mesh, result);
  write_result_hdf5_in(directory / result_file_name, scenario, scenario_text, mesh, result, inputs,
                       layout);
  write_text_atomically(directory / xdmf_file_name, make_xdmf(mesh, layout, result_file_name));
  write_summary(directory / summary_file_name, scenario, mesh, result, inputs);
}

}  // namespace valveplan::fem
