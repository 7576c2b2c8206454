// The XDMF 3 description of result.h5, so ParaView (Xdmf3 reader) and VisIt open the
// results: a temporal collection with one spatial collection per converged state, each
// with a quad grid, a triangle grid and a spring (polyline) grid — only those with
// elements — on the state's current positions, with the displacement as a node vector
// and the per-element fields as cell scalars.
#pragma once

#include <string>

#include "fem/core/mesh.hpp"
#include "fem/io/result_layout.hpp"

namespace valveplan::fem {

/// The XDMF document for a result file named `h5_file_name` (a path relative to the
/// XDMF file, normally "result.h5") written with `layout`.
std::string make_xdmf(const Mesh& mesh, const ResultLayout& layout,
                      const std::string& h5_file_name);

}  // namespace valveplan::fem
