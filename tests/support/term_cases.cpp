// Concatenation of every term family's finite-difference cases.
#include "tests/support/term_cases.hpp"

namespace valveplan::test {

std::vector<TermCase> all_term_cases() {
  std::vector<TermCase> all;
  for (auto family : {membrane_term_cases, bending_term_cases, spring_term_cases,
                      pressure_term_cases, contact_term_cases, surface_barrier_term_cases,
                      inertia_term_cases})
    for (auto& c : family()) all.push_back(std::move(c));
  return all;
}

}  // namespace valveplan::test
