// The parametric valve the generator and layout tests check in detail: sine-arch leaflet
// profiles with the first defaults' dimensions, given explicitly so that the expected
// numbers in those tests stay derivable by hand whatever the generator's defaults become.
#pragma once

#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::test {

/// Anterior 19 / P2 11.5 / P1, P3 10 / commissures 7.5 mm, profile exponents 1 (sine
/// arches), indentations 6 mm, chord slack 5 mm (P2 of the prolapse variant too); every
/// other parameter at its default.
fem::MitralValveParameters sine_arch_parameters();

}  // namespace valveplan::test
