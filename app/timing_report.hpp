// Where a run's time went, printed by the benchmarks (bench-inflation, bench-closure).
#pragma once

#include "fem/solver/timings.hpp"

namespace valveplan::app {

/// One line "<indent>shares: <term> p% (s), ... | step limit ... | solves p% | N
/// evaluations": every share relative to `total_seconds`.
void print_time_shares(const fem::Timings& timings, double total_seconds, const char* indent);

/// One line: symbolic analyses, Cholesky attempts per factorization, LU factorizations,
/// GMRES solves and their mean inner iterations.
void print_linear_algebra(const fem::Timings& timings, const char* indent);

}  // namespace valveplan::app
