// Writes a mesh and a one-step shell model as an FEBio 4 input file (febio_spec 4.0) that
// FEBio runs and that read_febio() reads back to the same mesh and sets. The physics is
// ValvePlan's scenario (scenario.hpp) mapped onto FEBio's features; the approximations are
// listed in docs/valve_import.md ("FEBio export") and in a comment at the top of the file:
//  - leaflets: FEBio shells (its own shell formulation, not ValvePlan's membrane +
//    Kirchhoff-Love hinge bending) with <shell_thickness>; Lee-Sacks as "uncoupled
//    isotropic Lee-Sacks" (c0, c1, c2, bulk modulus k), neo-Hookean as uncoupled
//    "Mooney-Rivlin" with c1 = mu / 2, c2 = 0; the exactly incompressible form has no FEBio
//    counterpart and is written with the bulk modulus of MaterialSpec;
//  - springs: tension-only laws as "nonlinear spring" (measure elongation, force curve
//    0 up to the slack, then slope f_s, extrapolated), linear laws as "linear spring";
//  - pressure: a "pressure" surface load with a load curve; FEBio pushes against the
//    facet normal, so ValvePlan's pressure along the normal is written negative;
//  - contact: FEBio's "contact potential" (the same Kamensky force law and parameters;
//    R0_min = the longest shell edge squared, as FEBio compares it with the squared
//    reference distance);
//  - boundary conditions: "zero displacement" / "prescribed displacement" on node sets;
//  - one step, STATIC, Newton (BFGS with no updates) with FEBio's default convergence
//    tolerances; pseudo-inertia (SolverSpec::mass_damping) is not exported.
// Units are ValvePlan's internal ones: mm, N, MPa, tonne/mm^3 (kPa inputs are divided by
// 1000).
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/scenario.hpp"

namespace valveplan::fem {

/// The model written around the mesh.
struct FebioExport {
  std::string title = "ValvePlan export";
  double thickness = 0.396;  ///< shell thickness h [mm]
  double density = 1.0e-9;   ///< [tonne/mm^3] (water); unused by a static analysis
  MaterialSpec material;     ///< the shells' material (every shell)
  std::vector<BoundarySpec> boundaries;
  std::optional<PressureSpec> pressure;
  std::vector<SpringSpec> springs;  ///< one discrete material per entry
  ContactSpec contact;
  std::vector<CurveSpec> curves;  ///< "ramp" (0,0)-(1,1) is added when not given
  StepSpec step;
  SolverSpec solver;
};

/// Writes the FEBio 4 file. Mesh layout (what read_febio() reads back):
///  - <Nodes> ids i + 1; shells in one <Elements> block per type (quad4, tri3), ids e + 1,
///    each block named after a shell set holding exactly its elements when there is one
///    (so no set is added on reading), else "shells_quad4"/"shells_tri3";
///  - every non-empty node set as a <NodeSet> (in its order), every other shell set as an
///    <ElementSet>;
///  - springs as <DiscreteSet>s: first one listing every spring in index order (named after
///    a spring set that holds them all, else "springs"), then one per other spring set;
///  - surfaces for the pressure and the contact, named after the shell set they cover.
/// Throws ConfigError for a boundary, pressure, spring or contact entry naming a set the
/// mesh lacks or a curve that is not defined.
void write_febio(const Mesh& mesh, const FebioExport& model, std::ostream& out);
/// Writes the file atomically; throws OutputError when it cannot be written.
void write_febio(const Mesh& mesh, const FebioExport& model, const std::filesystem::path& file);

}  // namespace valveplan::fem
