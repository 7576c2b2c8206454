// Export of a valve (generated or imported) to the formats the loader reads: FEBio 4 .feb
// with a runnable closing-valve model around it, legacy VTK .vtk and Abaqus .inp with all
// sets, and the TOML side file that carries what a mesh file cannot (chord stiffness and
// slack per group, the annulus' first node). read_valve(file, side file) of what these
// write gives back the same ValveModel (docs/valve_import.md, "Round trip").
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "fem/io/febio_anchors.hpp"
#include "fem/io/febio_writer.hpp"
#include "fem/io/scenario.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// The physics of the FEBio export of a valve. Defaults: DESIGN.md §2 systole: Lee-Sacks
/// leaflets 0.396 mm thick, 100 mmHg (13.332 kPa) ramped on all leaflets, closing (along
/// the atrial-side normals), leaflet self- and mutual contact, annulus and papillary tips
/// pinned, one step 0 -> 1.
struct ValveFebioOptions {
  /// The defaults (defined out of line: GCC 12 warns falsely, -Wmaybe-uninitialized, about
  /// temporaries of an aggregate initialized inline).
  ValveFebioOptions();

  double thickness = 0.396;  ///< leaflet thickness h [mm]
  MaterialSpec material;
  /// Pressure on the leaflets (default 13.332 kPa, closing, curve "ramp"); surface empty =
  /// shell set "leaflets" (or all shells).
  std::optional<PressureSpec> pressure;
  ContactSpec contact;        ///< enabled by default; surfaces empty = "leaflets" (or all shells)
  bool pin_annulus = true;    ///< zero displacement on node set "annulus"
  bool pin_papillary = true;  ///< zero displacement on node set "papillary_tips"
  std::vector<BoundarySpec> boundaries;  ///< further conditions (after the pins)
  /// The springs; empty = the valve's chord groups (chord_spring_specs).
  std::vector<SpringSpec> springs;
  std::vector<CurveSpec> curves;         ///< "ramp" is always defined
  StepSpec step;
  SolverSpec solver;
  /// Anchor springs (a compliant annulus), written as linear springs to fixed ground nodes
  /// ground_spring_length away along x, y and z (add_ground_springs, febio_anchors.hpp).
  std::vector<AnchorSpec> anchors;
  double ground_spring_length = default_ground_spring_length;  ///< L [mm]
};

/// The options of a scenario: thickness, material, pressure, contact, springs (a completed
/// valve scenario holds the chord groups with the file's overrides), curves, solver and
/// its boundary conditions (then pin_annulus/pin_papillary are off: the scenario says what
/// is fixed) and its anchor springs (a compliant annulus). Throws ConfigError("steps", ...)
/// when the scenario has more than one step (the export writes one FEBio step).
ValveFebioOptions febio_options_from_scenario(const Scenario& scenario);

/// The FebioExport of `valve`: the options' springs (by default one nonlinear spring per
/// chord group, chord_spring_specs), pins on "annulus" and "papillary_tips", pressure and
/// contact on the leaflets ("leaflets" set when the options leave the surface empty).
/// Without the options' anchors, which add nodes and springs to the mesh: write_valve_feb
/// adds them (add_ground_springs on a copy of the mesh and on this export).
FebioExport valve_febio_export(const ValveModel& valve, const ValveFebioOptions& options);

/// Writes valve_febio_export(valve, options) with write_febio (atomic), the options'
/// anchors added to the mesh and the model as ground springs (add_ground_springs): the file
/// then has 3 ground nodes and 3 springs per anchored node after the valve's own.
void write_valve_feb(const ValveModel& valve, const ValveFebioOptions& options,
                     const std::filesystem::path& file);
void write_valve_feb(const ValveModel& valve, const ValveFebioOptions& options, std::ostream& out);

/// Writes the valve's mesh with all its sets as legacy VTK (write_vtk, atomic).
void write_valve_vtk(const ValveModel& valve, const std::filesystem::path& file);

/// Writes the valve's mesh with all its sets and the chordae as T3D2 trusses as an
/// Abaqus .inp (write_abaqus, atomic).
void write_valve_inp(const ValveModel& valve, const std::filesystem::path& file);

/// Writes valve_side_file_text(valve) (valve_side_file.hpp) to a .toml file (atomic).
void write_valve_side_file(const ValveModel& valve, const std::filesystem::path& file);

/// The mesh file formats a valve is exported to.
enum class ValveMeshFormat { febio, abaqus, vtk };

/// The format a file's extension names: .feb, .inp or .vtk (any case); none for another.
std::optional<ValveMeshFormat> valve_mesh_format(const std::filesystem::path& file);

/// Writes the valve's mesh as `file` in `format` (FEBio with `options`, as write_valve_feb;
/// the others as write_valve_inp / write_valve_vtk) and its side file as `side`
/// (write_valve_side_file), as one output (write_texts_atomically, atomic_file.hpp): both
/// are written in full before either replaces its target, and a target that is a folder is
/// refused first, so a failure to write either leaves both as they were. Only another
/// process changing the folder between the two renames could leave a new mesh beside an
/// old side file.
void write_valve_and_side_file(const ValveModel& valve, ValveMeshFormat format,
                               const ValveFebioOptions& options, const std::filesystem::path& file,
                               const std::filesystem::path& side);

}  // namespace valveplan::fem
