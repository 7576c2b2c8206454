// A valve scenario (`valve = "builtin:prolapse"` or a valve mesh): the valve it names, and
// the loads, supports, chordae, contact and metrics it implies where the file is silent,
// so that a file holding only the `valve = ...` line runs the default closure of
// DESIGN.md §2 (100 mmHg on the leaflets, pinned annulus, fixed papillary tips, chordae as
// tension-only springs per group, leaflet contact, the clinical metrics).
#pragma once

#include "fem/io/scenario.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// Systolic transvalvular pressure of the default closure [mmHg] (DESIGN.md §2).
inline constexpr double default_closure_pressure_mmhg = 100.0;

/// The valve scenario.valve names (which must be set): builtin_valve(source, generator)
/// for a built-in name; otherwise the valve mesh file with its landmarks. Throws
/// ConfigError("valve") for an unknown built-in name, InputError for a bad mesh file.
ValveModel load_valve(const Scenario& scenario);

/// `scenario` with the valve defaults filled in (docs/scenario.md, "Valves"):
///  - no [[boundary]]: the papillary tips ("papillary_tips") fixed; the annulus fixed
///    (support = "pinned") or anchored to its reference positions by springs of
///    annulus.stiffness per node (support = "compliant"); any [[boundary]] replaces
///    these supports entirely;
///  - no [pressure]: 100 mmHg on the leaflets' ventricular side (closing), ramped;
///  - chordae: one tension-only [[springs]] entry per chord group with the valve's f_s and
///    slack; a [[springs]] entry of the file replaces the default of every group it
///    covers (it must cover whole groups: ConfigError "springs[i].spring_set" otherwise);
///  - metrics regions: the valve's segment sets (A1 ... P3, commissural) when unset.
/// Requires scenario.valve.
Scenario complete_valve_scenario(Scenario scenario, const ValveModel& valve);

}  // namespace valveplan::fem
