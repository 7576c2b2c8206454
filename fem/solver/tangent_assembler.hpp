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
// Mixed path. When some terms have a fixed pattern and others not (the valve: membrane,
// bending, pressure and chords with contact), the fixed ones go through the plan into a
// value array of their own and only the others build triplets; the tangent's pattern is
// the union of the two, rebuilt (a merge, not a sort of every triplet) only when the
// triplets' sequence changes. The sums are the same up to the order of addition.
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

  // Mixed path: fixed-pattern terms through a plan, the others (contact) through triplets.
  /// False unless some term of `terms` has a fixed Hessian pattern and some has not.
  /// Otherwise (building the plan of the fixed ones first when they or `free_index` differ
  /// from the plan's) scatter(k) is where the k-th fixed term (k counted over the fixed
  /// terms of `terms`, in order) sends its values, and the other terms append their triplets
  /// to triplets(), until assemble_mixed().
  bool begin_mixed(const std::vector<Contribution>& terms, const std::vector<int>& free_index);
  /// Builds *matrix from the fixed terms' values and triplets(): its pattern is the union of
  /// the plan's and the triplets', rebuilt only when the triplets' (row, column) sequence
  /// changed since the last call.
  void assemble_mixed(const std::vector<int>& free_index, int free_count, SparseMatrix* matrix);

  /// True when the last assemble() reused the cached plan, or the fast path reused its plan
  /// (the mixed path: the union pattern).
  bool reused() const { return reused_; }

 private:
  // The pattern of triplets() (united with `plan`'s when non-null, plan_to_union_ then
  // giving where each plan entry sits) into *pattern, and every triplet's slot in it.
  void rebuild(const std::vector<int>& free_index, int free_count, const SparseMatrix* plan,
               SparseMatrix* pattern);
  bool same_keys() const;
  // Whether the plan is of these terms, in this order, over these free DOFs.
  bool plan_matches(const std::vector<Contribution>& terms,
                    const std::vector<int>& free_index) const;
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
  // Mixed path: the fixed terms' values on the plan's pattern, the union pattern, where each
  // plan entry sits in it (the triplets' slots are slots_, their keys keys_).
  std::vector<double> plan_values_;
  SparseMatrix union_pattern_;
  std::vector<int> plan_to_union_;
  // Which pattern keys_ and slots_ index into.
  enum class KeysFor { nothing, triplet_plan, union_plan } keys_for_ = KeysFor::nothing;
};

}  // namespace valveplan::fem
