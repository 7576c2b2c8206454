// Wall-time accounting of a run, for benchmarks: per energy term, the sparse assembly of
// the tangent and the linear solves. Owned by the caller and passed down by pointer; no
// global state.
#pragma once

#include <map>
#include <string>

namespace valveplan::fem {

struct Timings {
  std::map<std::string, double> term_seconds;  ///< evaluate() time by term name [s]
  double sparse_assembly_seconds = 0.0;        ///< triplets -> compressed matrix [s]
  double step_limit_seconds = 0.0;             ///< max_step() of the terms (contact search) [s]
  std::map<std::string, double> term_step_limit_seconds;  ///< max_step() time by term name [s]
  double factorization_seconds = 0.0;          ///< symbolic + numeric factorization [s]
  double solve_seconds = 0.0;                  ///< back-substitution / GMRES [s]
  int evaluations = 0;                         ///< problem evaluations
  int factorizations = 0;
  int analyses = 0;                ///< symbolic analyses (tangent pattern changed)
  int ordering_searches = 0;       ///< analyses that searched a fill-reducing ordering
  double analysis_seconds = 0.0;   ///< symbolic analyses, within factorization_seconds [s]
  int cholesky_attempts = 0;       ///< numeric Cholesky factorizations, shifted retries included
  int lu_factorizations = 0;       ///< UMFPACK fallbacks (indefinite, or GMRES stagnated)
  long gmres_iterations = 0;       ///< inner iterations of the non-symmetric solves
  int gmres_solves = 0;
};

}  // namespace valveplan::fem
