// Writes the results of a simulation into an output folder: result.h5 (mesh, converged
// states with per-element fields, provenance), result.xdmf beside it for ParaView, and
// summary.json. Each file is written under a temporary name and renamed into place.
#pragma once

#include <filesystem>
#include <string_view>

#include "fem/core/mesh.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/scenario.hpp"
#include "fem/solver/simulation.hpp"

namespace valveplan::fem {

/// File names inside the output folder.
inline constexpr const char* result_file_name = "result.h5";
inline constexpr const char* xdmf_file_name = "result.xdmf";
inline constexpr const char* summary_file_name = "summary.json";

/// Writes `file` (HDF5) atomically. Layout (sizes: N nodes, M quads, T triangles, S
/// springs; integers are 32-bit, 0-based; reals are float64):
///  - attributes on "/": status ("converged" | "failed"), version;
///  - /mesh/nodes N x 3 reference positions [mm]; /mesh/quads M x 4; /mesh/triangles
///    T x 3; /mesh/springs S x 2; /mesh/quad_shells M and /mesh/triangle_shells T: the
///    index in Mesh::shells of each quad/triangle (element fields use this order);
///    /mesh/node_sets/<name>, /mesh/shell_sets/<name>, /mesh/spring_sets/<name>: indices
///    ('/' in a name is written as '_'; attribute "name" keeps the original);
///  - /steps (attribute count) and per converged state k = 0, 1, ...: /steps/<k> with
///    attributes name, time (pseudo-time), converged; datasets positions N x 3 [mm],
///    displacement N x 3 [mm] (x - X); quads/first_principal_stress_kpa M [kPa],
///    quads/first_principal_strain M [-], quads/contact_fraction M [-] (share of the
///    element in leaflet contact), quads/contact_pressure_kpa M [kPa], and the same under
///    triangles/ (T) — the field
///    datasets only when the simulation returned fields for that state;
///  - /restart, when the run converged: attributes state (the index k of the last state)
///    and terms (the model's term count), and per term i /restart/term_<i>/reals and
///    /restart/term_<i>/integers (1-D): the terms' history at that state
///    (SimulationResult::history), which read_restart (restart_reader.hpp) gives back for a
///    warm start from /steps/<k>;
///  - /provenance: string dataset scenario (the TOML text), attributes version,
///    git_hash, created (UTC), scenario_path, mesh_path, and per file of `inputs`
///    (input_files(scenario), provenance.hpp) <role>_sha256 (and <role>_path for those
///    other than the scenario and the mesh).
/// Throws OutputError when the file cannot be written (the target is then untouched).
void write_result_hdf5(const std::filesystem::path& file, const Scenario& scenario,
                       std::string_view scenario_text, const Mesh& mesh,
                       const SimulationResult& result, const std::vector<InputFile>& inputs);

/// Writes result.h5, then result.xdmf, then summary.json into `directory` (which must
/// exist), each atomically; summary.json last, so its presence means a complete set. The
/// input files (input_files(scenario), then `extra_inputs`, e.g. the result file a warm
/// start was read from) are hashed once, for both result.h5 and summary.json.
void write_results(const std::filesystem::path& directory, const Scenario& scenario,
                   std::string_view scenario_text, const Mesh& mesh, const SimulationResult& result,
                   const std::vector<InputFile>& extra_inputs = {});

}  // namespace valveplan::fem
