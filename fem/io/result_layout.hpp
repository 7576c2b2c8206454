// The layout of result.h5, shared by the HDF5 writer and the XDMF description of it: the
// split of shells into quad and triangle topologies, which converged states are stored,
// and the dataset paths. Keeping it in one place is what keeps the XDMF file pointing at
// datasets that exist.
#pragma once

#include <string>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/solver/simulation.hpp"

namespace valveplan::fem {

/// Dataset and group names inside result.h5.
namespace result_paths {
inline constexpr const char* nodes = "/mesh/nodes";                      ///< N x 3 [mm]
inline constexpr const char* quads = "/mesh/quads";                      ///< M x 4, 0-based
inline constexpr const char* triangles = "/mesh/triangles";              ///< T x 3, 0-based
inline constexpr const char* springs = "/mesh/springs";                  ///< S x 2, 0-based
inline constexpr const char* quad_shells = "/mesh/quad_shells";          ///< M: Mesh::shells index
inline constexpr const char* triangle_shells = "/mesh/triangle_shells";  ///< T
/// Group of converged state k (0-based): "/steps/<k>".
std::string step(int k);
/// The terms' history of the last state, for a warm start (SimulationResult::history).
inline constexpr const char* restart = "/restart";
/// Group of term k's history (0-based, the model's term order): "/restart/term_<k>".
std::string restart_term(int k);
}  // namespace result_paths

/// Names of the per-element fields, stored as <step>/quads/<name> and <step>/triangles/<name>.
inline const std::vector<std::string> element_field_names = {
    "first_principal_stress_kpa", "first_principal_strain", "contact_fraction",
    "contact_pressure_kpa"};

/// The values of field element_field_names[index] in `fields` (one per shell, or empty).
const std::vector<double>& element_field_values(const ElementFields& fields, size_t index);

struct ResultLayout {
  std::vector<int> quad_shells;      ///< indices into Mesh::shells of the quads, in order
  std::vector<int> triangle_shells;  ///< same for the triangles
  int state_count = 0;               ///< converged states stored (= result.positions.size())
  /// Per state: whether its ElementFields are stored (sizes match the shell count).
  std::vector<bool> has_fields;
  /// Name and pseudo-time of each stored state.
  std::vector<std::string> state_names;
  std::vector<double> state_times;
};

/// Builds the layout. Checks (VP_CHECK) that positions have 3 x node_count entries and
/// that non-empty fields have one value per shell. A state's name and time come from
/// result.steps[k] (or scenario.steps[k] when the report is missing).
ResultLayout make_result_layout(const Scenario& scenario, const Mesh& mesh,
                                const SimulationResult& result);

/// Element values `values` (one per shell) restricted to `shells`, in that order.
std::vector<double> select_elements(const std::vector<double>& values,
                                    const std::vector<int>& shells);

}  // namespace valveplan::fem
