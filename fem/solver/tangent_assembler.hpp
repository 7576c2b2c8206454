// Assembly of the sparse tangent over the free DOFs from the terms' full-index triplets,
// with a reused pattern: while the sequence of (row, column) indices is the same as in the
// previous call (static stencils: membrane, bending, springs, pressure), values are
// scattered straight into the cached compressed matrix, skipping the sort of a fresh
// setFromTriplets. When the sequence changes (contact pairs), the plan is rebuilt.
// The assembler also owns the triplet buffer, so its capacity survives between calls.
//
// Fast path. When every contributing term has a fixed Hessian pattern
// (EnergyTerm::has_fixed_hessian_pattern), the terms skip triplets altogether: the plan
// (compressed pattern and the slot of every value) is built once from the terms' dense
// blocks (EnergyTerm::hessian_blocks) and kept while the same terms, in the same order,
// contribute over the same free DOFs; each term then sends its values through a
// HessianScatter straight into the tangent's value array. The sums are the same, in the
// same order, as through triplets.
//
// One assembler per solve thread and per model; it is a workspace, not shared. The plan
// refers to the terms by address, so the terms must outlive the assembler's use with them.
#pragma once

#include <cstdint>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/types.hpp"

namespace valveplan::fem {

class TangentAssembler {
 public:
  /// One contributing term of an evaluation, with its weight.
  struct Contribution {
    const EnergyTerm* term = nullptr;
    double weight = 1.0;
  };

  // Triplet path.
  /// The buffer terms append their triplets (full DOF indices) to; cleared by begin().
  Triplets& triplets() { return triplets_; }
  void begin() { triplets_.clear(); }
  /// Builds *matrix (free_count x free_count) from triplets(): rows/columns with
  /// free_index[dof] < 0 are dropped, duplicates summed.
  void assemble(const std::vector<int>& free_index, int free_count, SparseMatrix* matrix);

  // Fast path.
  /// False unless every term of `terms` has a fixed Hessian pattern. Otherwise (building the
  /// plan first when `terms` or `free_index` differ from the plan's) *matrix gets the plan's
  /// pattern with zero values, and scatter(k) is where term k sends its values, until the
  /// next begin...() call.
  bool begin_scatter(const std::vector<Contribution>& terms, const std::vector<int>& free_index,
                     SparseMatrix* matrix);
  /// The destination of term `index`'s Hessian values (after begin_scatter returned true).
  HessianScatter scatter(int index) const;

  /// True when the last assemble() reused the cached plan, or the fast path reused its plan.
  bool reused() const { return reused_; }

 private:
  void rebuild(const std::vector<int>& free_index, int free_count);
  void build_scatter_plan(const std::vector<Contribution>& terms,
                          const std::vector<int>& free_index);
  Triplets triplets_;
  std::vector<std::uint64_t> keys_;  // (row << 32 | column) of each triplet of the plan
  std::vector<int> slots_;           // index into the matrix values, -1 if dropped
  SparseMatrix pattern_;
  int free_count_ = -1;
  bool reused_ = false;
  // Fast-path plan: its terms, the free DOF numbering, the pattern, the slot of each value
  // (term after term, in their triplet order), where each term's slots begin; and the
  // destination and weights of the current evaluation.
  std::vector<const EnergyTerm*> plan_terms_;
  std::vector<int> plan_free_index_;
  SparseMatrix plan_pattern_;
  std::vector<int> plan_slots_;
  std::vector<size_t> plan_begins_;
  double* scatter_values_ = nullptr;
  std::vector<double> scatter_weights_;
};

}  // namespace valveplan::fem
