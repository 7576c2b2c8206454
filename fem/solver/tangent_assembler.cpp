// Pattern-reusing tangent assembly (see the header).
#include "fem/solver/tangent_assembler.hpp"

#include <algorithm>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

std::uint64_t key_of(const Triplet& t) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t.row())) << 32) |
         static_cast<std::uint32_t>(t.col());
}

// Gives *matrix the structure of `pattern` (reusing its storage when it already has it) and
// zero values.
void take_pattern(const SparseMatrix& pattern, SparseMatrix* matrix) {
  const bool same =
      matrix->isCompressed() && matrix->rows() == pattern.rows() &&
      matrix->cols() == pattern.cols() && matrix->nonZeros() == pattern.nonZeros() &&
      std::equal(pattern.outerIndexPtr(), pattern.outerIndexPtr() + pattern.outerSize() + 1,
                 matrix->outerIndexPtr()) &&
      std::equal(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros(),
                 matrix->innerIndexPtr());
  if (!same) *matrix = pattern;
  std::fill(matrix->valuePtr(), matrix->valuePtr() + matrix->nonZeros(), 0.0);
}

}  // namespace

void TangentAssembler::begin(const std::vector<Contribution>& terms) {
  triplets_.clear();
  pending_terms_ = terms;
  pending_begins_.assign(1, 0);
}

void TangentAssembler::end_term(int index) {
  VP_CHECK(index + 1 == static_cast<int>(pending_begins_.size()), "end_term out of order");
  pending_begins_.push_back(triplets_.size());
}

void TangentAssembler::rebuild(const std::vector<int>& free_index, int free_count, bool keep_keys) {
  // Counting sort of the kept triplets by column, then per column the distinct rows in
  // order: the compressed pattern and every triplet's slot, without sorting triplets.
  const size_t count = triplets_.size();
  VP_CHECK(count <= UINT32_MAX, "too many Hessian triplets for one plan");
  if (keep_keys) {
    keys_.resize(count);
    for (size_t k = 0; k < count; ++k) keys_[k] = key_of(triplets_[k]);
  } else {
    std::vector<std::uint64_t>().swap(keys_);
  }
  slots_.assign(count, -1);
  std::vector<size_t> column_begin(free_count + 1, 0);
  for (const Triplet& t : triplets_) {
    const int i = free_index[t.row()], j = free_index[t.col()];
    if (i >= 0 && j >= 0) ++column_begin[j + 1];
  }
  for (int j = 0; j < free_count; ++j) column_begin[j + 1] += column_begin[j];
  std::vector<size_t> fill(column_begin.begin(), column_begin.end() - 1);
  std::vector<std::uint32_t> by_column(column_begin.back());  // triplet indices
  for (size_t k = 0; k < count; ++k) {
    const Triplet& t = triplets_[k];
    const int i = free_index[t.row()], j = free_index[t.col()];
    if (i >= 0 && j >= 0) by_column[fill[j]++] = static_cast<std::uint32_t>(k);
  }
  std::vector<int> outer(free_count + 1, 0), inner;
  inner.reserve(column_begin.back() / 4);
  std::vector<int> last_column(free_count, -1);  // column in which row i was last seen
  std::vector<int> position(free_count, 0);      // slot of row i in the current column
  std::vector<int> rows;
  for (int j = 0; j < free_count; ++j) {
    rows.clear();
    for (size_t p = column_begin[j]; p < column_begin[j + 1]; ++p) {
      const int i = free_index[triplets_[by_column[p]].row()];
      if (last_column[i] != j) {
        last_column[i] = j;
        rows.push_back(i);
      }
    }
    std::sort(rows.begin(), rows.end());
    for (const int i : rows) {
      position[i] = static_cast<int>(inner.size());
      inner.push_back(i);
    }
    outer[j + 1] = static_cast<int>(inner.size());
    for (size_t p = column_begin[j]; p < column_begin[j + 1]; ++p) {
      const size_t k = by_column[p];
      slots_[k] = position[free_index[triplets_[k].row()]];
    }
  }
  pattern_.resize(free_count, free_count);
  pattern_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern_.innerIndexPtr());
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + inner.size(), 0.0);
  free_count_ = free_count;
}

void TangentAssembler::assemble(const std::vector<int>& free_index, int free_count,
                                SparseMatrix* matrix) {
  reused_ = free_count == free_count_ && keys_.size() == triplets_.size();
  if (reused_) {
    for (size_t k = 0; k < triplets_.size(); ++k)
      if (keys_[k] != key_of(triplets_[k])) {
        reused_ = false;
        break;
      }
  }
  // A plan of fixed-pattern terms alone (all of them marked) serves the fast path from now
  // on: the triplets and their keys are then no longer needed.
  const bool all_marked = pending_begins_.size() == pending_terms_.size() + 1 &&
                          pending_begins_.back() == triplets_.size();
  const bool all_fixed =
      !pending_terms_.empty() &&
      std::all_of(pending_terms_.begin(), pending_terms_.end(),
                  [](const Contribution& c) { return c.term->has_fixed_hessian_pattern(); });
  const bool fast_path_plan = all_marked && all_fixed;
  if (!reused_) rebuild(free_index, free_count, !fast_path_plan);
  take_pattern(pattern_, matrix);
  double* values = matrix->valuePtr();
  for (size_t k = 0; k < triplets_.size(); ++k)
    if (slots_[k] >= 0) values[slots_[k]] += triplets_[k].value();

  plan_terms_.clear();
  if (fast_path_plan) {
    for (const Contribution& c : pending_terms_) plan_terms_.push_back(c.term);
    plan_begins_ = pending_begins_;
    plan_free_index_ = free_index;
    Triplets().swap(triplets_);
    std::vector<std::uint64_t>().swap(keys_);
  }
  pending_terms_.clear();
  pending_begins_.clear();
}

bool TangentAssembler::begin_scatter(const std::vector<Contribution>& terms,
                                     const std::vector<int>& free_index, SparseMatrix* matrix) {
  reused_ = false;
  if (plan_terms_.empty() || terms.size() != plan_terms_.size()) return false;
  for (size_t k = 0; k < terms.size(); ++k)
    if (terms[k].term != plan_terms_[k]) return false;
  if (free_index != plan_free_index_) return false;
  take_pattern(pattern_, matrix);
  scatter_values_ = matrix->valuePtr();
  scatter_weights_.clear();
  for (const Contribution& c : terms) scatter_weights_.push_back(c.weight);
  reused_ = true;
  return true;
}

HessianScatter TangentAssembler::scatter(int index) const {
  VP_CHECK(reused_ && index >= 0 && index < static_cast<int>(scatter_weights_.size()),
           "scatter() without a matching begin_scatter()");
  HessianScatter destination;
  destination.values = scatter_values_;
  destination.slots = slots_.data() + plan_begins_[index];
  destination.weight = scatter_weights_[index];
  return destination;
}

}  // namespace valveplan::fem
