// The cases of the finite-difference suite that runs over every energy term: each case is
// one term on a tiny mesh built in code plus the states (random, compressed, stretched)
// at which its gradient and Hessian are checked. Each source folder's term family
// provides its list in tests/support/cases/<family>_cases.cpp.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "fem/core/energy_term.hpp"

namespace valveplan::test {

struct TermCase {
  std::string name;                       ///< unique, [A-Za-z0-9_] (a gtest name)
  std::shared_ptr<fem::EnergyTerm> term;  ///< owns whatever mesh data it needs
  std::vector<fem::VectorXd> states;      ///< full DOF vectors to check at
  double tolerance = 1e-6;                ///< relative error bound (issue #2: 1e-6)
  double step = 1e-4;                     ///< FD step [mm]
};

std::vector<TermCase> membrane_term_cases();
std::vector<TermCase> bending_term_cases();
std::vector<TermCase> spring_term_cases();
std::vector<TermCase> pressure_term_cases();
std::vector<TermCase> contact_term_cases();
std::vector<TermCase> surface_barrier_term_cases();
std::vector<TermCase> inertia_term_cases();

/// gtest prints a case by its name.
inline void PrintTo(const TermCase& c, std::ostream* out) { *out << c.name; }

/// Every case above, concatenated.
std::vector<TermCase> all_term_cases();

}  // namespace valveplan::test
