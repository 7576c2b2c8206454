// Where a run's time went (see the header).
#include "app/timing_report.hpp"

#include <cstdio>

namespace valveplan::app {

void print_time_shares(const fem::Timings& timings, double total_seconds, const char* indent) {
  const auto percent = [&](double seconds) { return 100.0 * seconds / total_seconds; };
  std::printf("%sshares:", indent);
  for (const auto& [name, seconds] : timings.term_seconds)
    std::printf(" %s %.0f%% (%.2f s)", name.c_str(), percent(seconds), seconds);
  std::printf(" | step limit (contact search) %.0f%% (", percent(timings.step_limit_seconds));
  const char* separator = "";
  for (const auto& [name, seconds] : timings.term_step_limit_seconds) {
    if (seconds < 0.005) continue;  // terms without a step limit
    std::printf("%s%s %.2f s", separator, name.c_str(), seconds);
    separator = ", ";
  }
  std::printf(
      ") | sparse assembly %.0f%% (%.2f s) | factorization"
      " %.0f%% (%d, %.2f s) | solves %.0f%% (%.2f s) | %d evaluations\n",
      percent(timings.sparse_assembly_seconds), timings.sparse_assembly_seconds,
      percent(timings.factorization_seconds), timings.factorizations, timings.factorization_seconds,
      percent(timings.solve_seconds), timings.solve_seconds, timings.evaluations);
}

void print_linear_algebra(const fem::Timings& timings, const char* indent) {
  std::printf(
      "%slinear algebra: %d analyses (%d ordering searches, %.2f s), %d Cholesky attempts for "
      "%d factorizations, %d LU, %d GMRES solves (%.1f iterations each)\n",
      indent, timings.analyses, timings.ordering_searches, timings.analysis_seconds,
      timings.cholesky_attempts, timings.factorizations, timings.lu_factorizations,
      timings.gmres_solves,
      timings.gmres_solves > 0
          ? static_cast<double>(timings.gmres_iterations) / timings.gmres_solves
          : 0.0);
}

}  // namespace valveplan::app
