// Reading back a warm start from a result file (result.h5, result_writer.hpp): the last
// converged state's positions and pseudo-time, and the terms' history written with it
// (/restart), as the SimulationStart of a later run (simulation.hpp). A run started so
// restores the contact pair filter that state was solved under: from the same scenario it
// is in balance there (no Newton step), and a changed one (other chord stiffness, another
// pressure) starts from the old equilibrium (docs/closure_history.md, "Closure benchmark,
// 2026-12-24": 3-5 steps for the prolapse with its P2 chords 5-50 % stiffer, against 260-290
// for a cold closure).
#pragma once

#include <filesystem>

#include "fem/solver/simulation.hpp"

namespace valveplan::fem {

/// The start in `file` (a result.h5): positions of /steps/<k> (k = /restart's attribute
/// state) as a full DOF vector, its attribute time, and the history of /restart (each term's
/// with its term's name, attribute term; empty where a file of 2026-12-24 has none). Throws
/// InputError(file, 0, ...) when the file cannot be read as a result file, has no /restart
/// (a run that did not converge, or one written before 2026-12-24), or holds a state of
/// another size than `node_count` nodes (naming both counts).
SimulationStart read_restart(const std::filesystem::path& file, int node_count);

/// The result file a start argument names (`valveplan simulate --start`, the closure
/// bench's --start-state and --load-state): `path` itself, or the result.h5 in it when it
/// is a folder (a run's output folder).
std::filesystem::path restart_file_of(const std::filesystem::path& path);

}  // namespace valveplan::fem
