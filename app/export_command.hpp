// `valveplan export SCENARIO.toml --out FILE`: writes the scenario's valve (built-in, on a
// measured annulus, or imported) in the format of FILE's extension, with the side file
// FILE.toml beside it (docs/valve_import.md, "Export"):
//   .feb  FEBio 4: the mesh with its sets, the material, the chord springs, the supports,
//         the pressure, the contact and one step, all from the scenario, for FEBio to run
//         (the approximations are in fem/io/febio_writer.hpp);
//   .inp  Abaqus, .vtk legacy VTK: the mesh with all its sets, the chordae as trusses /
//         lines.
// The side file holds what a mesh file cannot (each chord group's stiffness and slack,
// the annulus loop's start), so `valve = "FILE"` with `landmarks = "FILE.toml"` reads the
// same valve back. Every input is read and checked before anything is written.
#pragma once

#include <filesystem>

namespace valveplan::app {

struct ExportOptions {
  std::filesystem::path scenario;  ///< a valve scenario (valve = ...)
  std::filesystem::path output;    ///< the file to write: .feb, .inp or .vtk
};

/// Runs the command; returns an ExitCode: 0 written (the two paths printed on stdout), 2 bad
/// input (not a valve scenario, an unknown extension, a bad scenario, a scenario FEBio
/// cannot express), 3 a file could not be written.
int run_export(const ExportOptions& options);

}  // namespace valveplan::app
