// The sine-arch test valve's parameters (see the header).
#include "tests/support/sine_arch_valve.hpp"

namespace valveplan::test {

fem::MitralValveParameters sine_arch_parameters() {
  fem::MitralValveParameters p;
  p.anterior_height = 19.0;
  p.posterior_height = 11.5;
  p.posterior_side_scallop_height = 10.0;
  p.commissural_height = 7.5;
  p.indentation_height = 6.0;
  p.posterior_indentation_height = 6.0;
  p.anterior_profile_exponent = 1.0;
  p.scallop_profile_exponent = 1.0;
  p.chord_slack = 5.0;
  p.prolapse_chord_slack = 5.0;
  return p;
}

}  // namespace valveplan::test
