// A simulation scenario: what `valveplan simulate SCENARIO.toml` reads. Plain structs with
// units in the member comments; user-facing moduli and pressures are in kPa (as the paper
// prints them) and converted to MPa by the model builder. Every key and its default is
// documented in docs/scenario.md; read_scenario() rejects unknown keys and out-of-range
// values with a ConfigError naming the key.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::fem {

/// Defaults of a valve scenario's solver and step (closure from the open reference):
/// pseudo-inertia c = 1e-3 N/mm^3 (a 1 mm move of the leaflets costs 1 kPa, 7.5 % of the
/// systolic pressure) and increments of a quarter of the ramp.
inline constexpr double valve_mass_damping = 1e-3;
inline constexpr double valve_initial_increment = 0.25;
/// Default trust radius of a valve's pseudo-transient steps, in median shell edges: about
/// half an element, within which a step's linearization of the leaflets' rotations holds.
/// 0.31 mm on the default mesh (median edge 0.51 mm: the refined commissures' columns are
/// 1/3 mm apart) and 0.50 mm on the uniform 1 mm grid (median edge 0.84 mm); measured on
/// the uniform grid's prolapse closure at 0.3, 0.5, 0.75 and 1.0 mm (docs/
/// closure_history.md, "Closure benchmark"). On the default mesh a fixed 0.5 mm took
/// 432 / 1,044 (a cut-back) / 485 steps against 312 / 350 / 435 (README, "Closure
/// benchmark"): the refined elements want the shorter steps the median gives them.
inline constexpr double valve_trust_radius_edges = 0.6;

/// Pressure conversion [kPa per mmHg] (101.325 kPa / 760 mmHg).
inline constexpr double kpa_per_mmhg = 0.13332236842105263;

/// A piecewise-linear load curve, constant beyond its ends.
struct CurveSpec {
  std::string name;
  std::vector<std::array<double, 2>> points;  ///< (time [-], value [-]), times increasing
};

struct MaterialSpec {
  std::string type = "lee-sacks";  ///< "lee-sacks" | "neo-hookean"
  double c0_kpa = 200.0;           ///< Lee-Sacks c0 [kPa] (DESIGN §2)
  double c1_kpa = 2968.4;          ///< Lee-Sacks c1 [kPa]
  double c2 = 0.2661;              ///< Lee-Sacks c2 [-]
  double shear_modulus_kpa = 200.0;  ///< neo-Hookean mu [kPa]
  bool incompressible = true;      ///< exact J = 1, else bulk modulus below
  double bulk_modulus_kpa = 5000.0;  ///< K [kPa] for the nearly incompressible form
  bool bending = true;             ///< add Kirchhoff-Love hinge bending
};

/// Fixed or prescribed components on a node set. Displacement = value * curve(t).
struct BoundarySpec {
  std::string node_set;
  std::array<bool, 3> components{true, true, true};  ///< x, y, z constrained
  std::array<double, 3> displacement{0.0, 0.0, 0.0};  ///< prescribed value at curve = 1 [mm]
  std::string curve;  ///< empty: fixed at the reference position
};

struct PressureSpec {
  double value_kpa = 0.0;   ///< magnitude at curve = 1 [kPa] (100 mmHg = 13.332 kPa)
  std::string surface;      ///< shell set; empty = all shells
  bool reverse = false;     ///< false: pushes along the element normal (x1-x0)x(x2-x0)
  std::string curve = "ramp";
};

struct SpringSpec {
  std::string spring_set;        ///< spring set; empty = all springs
  std::string law = "tension-only";  ///< "tension-only" | "linear"
  double stiffness = 0.06;       ///< f_s [N/mm] (60 mN/mm, DESIGN §2)
  double slack = 0.0;            ///< delta [mm] (tension-only only)
};

struct ContactSpec {
  bool enabled = false;
  std::vector<std::string> surfaces;  ///< shell sets; empty = all shells as one surface
  bool self_contact = true;           ///< pairs within one surface too
  double k_c = 1.3e-4;    ///< potential scale [N] (DESIGN §2: 2 x 6.5e-5)
  double p = 4.0;         ///< exponent [-]
  double r_in = 0.2;      ///< R_in [mm]
  double r_out = 0.5;     ///< R_out [mm]
  double w_tol = 0.6;     ///< normal tolerance [-]
  int quadrature = 0;     ///< contact Gauss points per direction on quads (0 = automatic, 2-4)
  std::string pairs = "points";  ///< pair selection: "points" or "elements" (ContactTerm rule 4)
  /// The surface barrier (fem/terms/surface_barrier.hpp; not in the published method) that
  /// keeps the triangulated leaflet surfaces from crossing, over the contact surfaces' shells.
  bool barrier = true;
  double barrier_distance = 0.1;   ///< d^ [mm]
  double barrier_stiffness = 0.1;  ///< kappa [N/mm]
};

struct StepSpec {
  std::string name = "step";
  double end_time = 1.0;           ///< pseudo-time at the end of the step [-]
  double initial_increment = 0.1;  ///< [-]
  double min_increment = 1e-5;     ///< [-]
  double max_increment = 0.5;      ///< [-]
  bool pressure = true;            ///< pressure active in this step
  bool contact = true;             ///< contact active (when enabled)
};

struct SolverSpec {
  double residual_tolerance = 1e-8;  ///< relative to the load scale [-]
  int max_iterations = 30;           ///< Newton iterations per increment
  double mass_damping = 0.0;         ///< rho/dt^2 scale of the pseudo-inertia [N/mm^3]; 0 = off
  int max_damped_steps = 300;        ///< pseudo-transient steps per increment before a cut-back
  /// GMRES iterations a pseudo-transient step may spend with the held (earlier)
  /// factorization before factorizing its own (SteppingOptions::held_factor_iterations);
  /// 0 = factorize every step. Acts only with mass_damping > 0.
  int held_factor_iterations = 40;
  /// Trust radius of a pseudo-transient step [mm] (SteppingOptions::step_trust_radius);
  /// unset: 0 (none), or for valves valve_trust_radius_edges x the median shell edge.
  std::optional<double> step_trust_radius;
  /// How pseudo-transient steps are judged (SteppingOptions::step_control): "residual"
  /// (the residual's norm) or "energy" (the energy against its quadratic model).
  std::string step_control = "residual";
};

/// Springs tying each node of a set to its reference position (zero rest length), e.g. a
/// compliant annulus (DESIGN.md §2: k = 0.3 N/mm per annulus node).
struct AnchorSpec {
  std::string node_set;
  double stiffness = 0.3;  ///< k [N/mm] per node, in each of x, y, z
};

/// How a valve's annulus is held (DESIGN.md §2).
enum class AnnulusSupport {
  pinned,     ///< every annulus node fixed
  compliant,  ///< every annulus node on springs of annulus_stiffness to its reference position
};

/// The valve a scenario closes instead of a bare mesh: `valve = "builtin:..."` or a mesh
/// file with landmarks. Completed into loads, supports, chordae and metrics by
/// complete_valve_scenario() (fem/valve/valve_scenario.hpp).
struct ValveSpec {
  /// "builtin:normal" | "builtin:prolapse" | "builtin:dilated", or the resolved path of a
  /// valve mesh file.
  std::string source;
  bool builtin = false;                 ///< source names a built-in valve
  std::filesystem::path landmarks;      ///< side file naming the sets (mesh files; may be empty)
  MitralValveParameters generator;      ///< [generator] (built-in valves only)
  /// [generator] annulus_file / papillary_file: a measured skeleton (CSV, resolved paths)
  /// the built-in valve is generated on instead of the saddle annulus; empty = none.
  std::filesystem::path annulus_file;
  std::filesystem::path papillary_file;
  AnnulusSupport annulus = AnnulusSupport::pinned;
  double annulus_stiffness = 0.3;       ///< k [N/mm] per annulus node (compliant)
};

/// The clinical metrics (DESIGN.md §5) computed at every converged state.
struct MetricsSpec {
  bool enabled = false;                ///< on by default for valves
  std::string annulus_set = "annulus";  ///< node set, in loop order
  std::string leaflet_set = "leaflets";  ///< shell set; empty = all shells
  /// Shell sets reported per region; empty = those of A1..P3 and the commissural
  /// leaflets that exist in the mesh.
  std::vector<std::string> regions;
  double roa_resolution = 0.0;         ///< ROA patch edge [mm]; 0 = the thickness
  /// The ROA's atrial side (any length); zero = automatic: for valves the valve frame's z
  /// (toward the atrium, set by complete_valve_scenario), else from the leaflets' hang.
  std::array<double, 3> atrial_direction{0.0, 0.0, 0.0};
  double contact_pressure_threshold_kpa = 0.0;  ///< CA: minimum normal pressure [kPa]
  double percentile = 95.0;            ///< E1/S1 percentile [%]
  /// Coaptation gap on cuts (fem/metrics/coaptation_gap.hpp): the shell sets of its two
  /// sides and the node set of the line's two ends; computed when all three are set
  /// (valves: "anterior"; "posterior" and "commissural"; "commissures").
  std::vector<std::string> coaptation_anterior;
  std::vector<std::string> coaptation_posterior;
  std::string coaptation_line_set;
  double coaptation_spacing = 0.1;     ///< between cuts [mm]
  bool area_weighted = false;          ///< area-weighted percentiles and means
};

struct Scenario {
  std::filesystem::path source;      ///< the scenario file (for messages)
  std::filesystem::path mesh;        ///< resolved mesh path (.inp, .vtk); empty for built-in valves
  std::optional<ValveSpec> valve;    ///< set by `valve = ...`
  double thickness = 0.396;          ///< leaflet thickness h [mm]
  MaterialSpec material;
  std::vector<BoundarySpec> boundaries;
  std::optional<PressureSpec> pressure;
  std::vector<SpringSpec> springs;
  std::vector<AnchorSpec> anchors;
  ContactSpec contact;
  std::vector<CurveSpec> curves;     ///< "ramp" (0,0)-(1,1) is always defined
  std::vector<StepSpec> steps;       ///< default: one step 0 -> 1
  SolverSpec solver;
  MetricsSpec metrics;
  std::vector<std::string> report_node_sets;  ///< empty: every node set of the mesh
};

}  // namespace valveplan::fem
