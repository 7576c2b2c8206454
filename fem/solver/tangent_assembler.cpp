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
  const Eigen::Index n = pattern.outerSize(), nonzeros = pattern.nonZeros();
  const bool same = matrix->isCompressed() && matrix->rows() == pattern.rows() &&
                    matrix->cols() == pattern.cols() && matrix->nonZeros() == nonzeros &&
                    std::equal(pattern.outerIndexPtr(), pattern.outerIndexPtr() + n + 1,
                               matrix->outerIndexPtr()) &&
                    std::equal(pattern.innerIndexPtr(), pattern.innerIndexPtr() + nonzeros,
                               matrix->innerIndexPtr());
  if (!same) {  // the structure only: the values are zeroed below
    matrix->resize(pattern.rows(), pattern.cols());
    matrix->resizeNonZeros(nonzeros);
    std::copy(pattern.outerIndexPtr(), pattern.outerIndexPtr() + n + 1, matrix->outerIndexPtr());
    std::copy(pattern.innerIndexPtr(), pattern.innerIndexPtr() + nonzeros, matrix->innerIndexPtr());
  }
  std::fill(matrix->valuePtr(), matrix->valuePtr() + nonzeros, 0.0);
}

// Builds a compressed-column pattern one column at a time: the rows offered for the
// current column (any order, repeats allowed) become its distinct rows in increasing order
// when the column is closed; slot(i) is then where row i's entry of that column sits.
class ColumnPatternBuilder {
 public:
  ColumnPatternBuilder(int size, size_t capacity)
      : outer_(size + 1, 0), last_column_(size, -1), position_(size, 0) {
    inner_.reserve(capacity);  // an upper bound; pages never written cost nothing
  }
  void offer(int row) {
    if (last_column_[row] == column_) return;
    last_column_[row] = column_;
    rows_.push_back(row);
  }
  void close_column() {
    std::sort(rows_.begin(), rows_.end());
    for (const int i : rows_) {
      position_[i] = static_cast<int>(inner_.size());
      inner_.push_back(i);
    }
    rows_.clear();
    outer_[++column_] = static_cast<int>(inner_.size());
  }
  int slot(int row) const { return position_[row]; }
  // The pattern of the closed columns, with zero values.
  void write(SparseMatrix* pattern) const {
    const int n = static_cast<int>(outer_.size()) - 1;
    pattern->resize(n, n);
    pattern->resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
    std::copy(outer_.begin(), outer_.end(), pattern->outerIndexPtr());
    std::copy(inner_.begin(), inner_.end(), pattern->innerIndexPtr());
    std::fill(pattern->valuePtr(), pattern->valuePtr() + inner_.size(), 0.0);
  }

 private:
  std::vector<int> outer_, inner_;
  std::vector<int> last_column_;  // column in which row i was last offered
  std::vector<int> position_;     // slot of row i in the last closed column
  std::vector<int> rows_;
  int column_ = 0;
};

}  // namespace

void TangentAssembler::rebuild(const std::vector<int>& free_index, int free_count,
                               const SparseMatrix* plan, SparseMatrix* pattern) {
  // Counting sort of the kept triplets by column, then per column the distinct rows in
  // order (the plan's first, when there is one): the compressed pattern and every
  // triplet's slot (and every plan entry's), without sorting triplets.
  const size_t count = triplets_.size();
  VP_CHECK(count <= UINT32_MAX, "too many Hessian triplets for one plan");
  VP_CHECK(!plan || plan->cols() == free_count, "plan and triplets over different free DOFs");
  keys_.resize(count);
  for (size_t k = 0; k < count; ++k) keys_[k] = key_of(triplets_[k]);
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
  const int* plan_outer = plan ? plan->outerIndexPtr() : nullptr;
  const int* plan_inner = plan ? plan->innerIndexPtr() : nullptr;
  plan_to_union_.assign(plan ? plan->nonZeros() : 0, -1);
  ColumnPatternBuilder builder(free_count, plan_to_union_.size() + column_begin.back());
  for (int j = 0; j < free_count; ++j) {
    if (plan)
      for (int p = plan_outer[j]; p < plan_outer[j + 1]; ++p) builder.offer(plan_inner[p]);
    for (size_t p = column_begin[j]; p < column_begin[j + 1]; ++p)
      builder.offer(free_index[triplets_[by_column[p]].row()]);
    builder.close_column();
    if (plan)
      for (int p = plan_outer[j]; p < plan_outer[j + 1]; ++p)
        plan_to_union_[p] = builder.slot(plan_inner[p]);
    for (size_t p = column_begin[j]; p < column_begin[j + 1]; ++p) {
      const size_t k = by_column[p];
      slots_[k] = builder.slot(free_index[triplets_[k].row()]);
    }
  }
  builder.write(pattern);
  free_count_ = free_count;
  keys_for_ = plan ? KeysFor::union_plan : KeysFor::triplet_plan;
}

bool TangentAssembler::same_keys() const {
  if (keys_.size() != triplets_.size()) return false;
  for (size_t k = 0; k < triplets_.size(); ++k)
    if (keys_[k] != key_of(triplets_[k])) return false;
  return true;
}

void TangentAssembler::assemble(const std::vector<int>& free_index, int free_count,
                                SparseMatrix* matrix) {
  reused_ = keys_for_ == KeysFor::triplet_plan && free_count == free_count_ && same_keys();
  if (!reused_) rebuild(free_index, free_count, nullptr, &pattern_);
  take_pattern(pattern_, matrix);
  double* values = matrix->valuePtr();
  for (size_t k = 0; k < triplets_.size(); ++k)
    if (slots_[k] >= 0) values[slots_[k]] += triplets_[k].value();
}

bool TangentAssembler::begin_mixed(const std::vector<Contribution>& terms,
                                   const std::vector<int>& free_index) {
  reused_ = false;
  scatter_weights_.clear();
  triplets_.clear();
  std::vector<Contribution> fixed;
  for (const Contribution& c : terms)
    if (c.term->has_fixed_hessian_pattern()) fixed.push_back(c);
  if (fixed.empty() || fixed.size() == terms.size()) return false;
  if (!plan_matches(fixed, free_index)) build_scatter_plan(fixed, free_index);
  plan_values_.assign(plan_pattern_.nonZeros(), 0.0);
  scatter_values_ = plan_values_.data();
  for (const Contribution& c : fixed) scatter_weights_.push_back(c.weight);
  return true;
}

void TangentAssembler::assemble_mixed(const std::vector<int>& free_index, int free_count,
                                      SparseMatrix* matrix) {
  reused_ = keys_for_ == KeysFor::union_plan && free_count == free_count_ && same_keys();
  if (!reused_) rebuild(free_index, free_count, &plan_pattern_, &union_pattern_);
  take_pattern(union_pattern_, matrix);
  double* values = matrix->valuePtr();
  for (size_t p = 0; p < plan_values_.size(); ++p) values[plan_to_union_[p]] += plan_values_[p];
  for (size_t k = 0; k < triplets_.size(); ++k)
    if (slots_[k] >= 0) values[slots_[k]] += triplets_[k].value();
}

bool TangentAssembler::plan_matches(const std::vector<Contribution>& terms,
                                    const std::vector<int>& free_index) const {
  if (terms.size() != plan_terms_.size() || free_index != plan_free_index_) return false;
  for (size_t k = 0; k < terms.size(); ++k)
    if (terms[k].term != plan_terms_[k]) return false;
  return true;
}

void TangentAssembler::build_scatter_plan(const std::vector<Contribution>& terms,
                                          const std::vector<int>& free_index) {
  // All blocks, term after term; block b's values start at slot index block_first[b].
  HessianBlocks blocks;
  plan_begins_.clear();
  std::vector<size_t> block_first{0};
  for (const Contribution& c : terms) {
    const size_t first_block = blocks.count();
    c.term->hessian_blocks(&blocks);
    plan_begins_.push_back(block_first.back());
    for (size_t b = first_block; b < blocks.count(); ++b) {
      const size_t m = blocks.offsets[b + 1] - blocks.offsets[b];
      block_first.push_back(block_first.back() + m * m);
    }
  }
  const int free_count =
      1 + (free_index.empty() ? -1 : *std::max_element(free_index.begin(), free_index.end()));
  for (const int dof : blocks.dofs)
    VP_CHECK(dof >= 0 && dof < static_cast<int>(free_index.size()), "block DOF out of range");
  const auto free_of = [&](int dof) { return free_index[dof]; };
  // Which (block, local column) pairs touch each free column.
  struct Incidence {
    int block;
    int column;
  };
  std::vector<size_t> incidence_begin(free_count + 1, 0);
  for (const int dof : blocks.dofs)
    if (free_of(dof) >= 0) ++incidence_begin[free_of(dof) + 1];
  for (int j = 0; j < free_count; ++j) incidence_begin[j + 1] += incidence_begin[j];
  std::vector<Incidence> incidence(incidence_begin.back());
  {
    std::vector<size_t> fill(incidence_begin.begin(), incidence_begin.end() - 1);
    for (size_t b = 0; b < blocks.count(); ++b)
      for (size_t p = blocks.offsets[b]; p < blocks.offsets[b + 1]; ++p)
        if (const int j = free_of(blocks.dofs[p]); j >= 0)
          incidence[fill[j]++] = {static_cast<int>(b), static_cast<int>(p - blocks.offsets[b])};
  }
  // Column by column: the distinct free rows of the touching blocks, in order, then the
  // slot of every value of those blocks in this column.
  plan_slots_.assign(block_first.back(), -1);
  ColumnPatternBuilder builder(free_count, block_first.back());
  for (int j = 0; j < free_count; ++j) {
    for (size_t q = incidence_begin[j]; q < incidence_begin[j + 1]; ++q) {
      const int b = incidence[q].block;
      for (size_t p = blocks.offsets[b]; p < blocks.offsets[b + 1]; ++p)
        if (const int i = free_of(blocks.dofs[p]); i >= 0) builder.offer(i);
    }
    builder.close_column();
    for (size_t q = incidence_begin[j]; q < incidence_begin[j + 1]; ++q) {
      const int b = incidence[q].block;
      const size_t begin = blocks.offsets[b], m = blocks.offsets[b + 1] - begin;
      int* slot = plan_slots_.data() + block_first[b] + incidence[q].column * m;
      for (size_t r = 0; r < m; ++r)
        if (const int i = free_of(blocks.dofs[begin + r]); i >= 0) slot[r] = builder.slot(i);
    }
  }
  builder.write(&plan_pattern_);
  if (keys_for_ == KeysFor::union_plan) keys_for_ = KeysFor::nothing;  // merged another plan
  plan_terms_.clear();
  for (const Contribution& c : terms) plan_terms_.push_back(c.term);
  plan_free_index_ = free_index;
}

bool TangentAssembler::begin_scatter(const std::vector<Contribution>& terms,
                                     const std::vector<int>& free_index, SparseMatrix* matrix) {
  reused_ = false;
  scatter_weights_.clear();
  if (terms.empty() || !std::all_of(terms.begin(), terms.end(), [](const Contribution& c) {
        return c.term->has_fixed_hessian_pattern();
      }))
    return false;
  const bool same_plan = plan_matches(terms, free_index);
  if (!same_plan) build_scatter_plan(terms, free_index);
  take_pattern(plan_pattern_, matrix);
  scatter_values_ = matrix->valuePtr();
  for (const Contribution& c : terms) scatter_weights_.push_back(c.weight);
  reused_ = same_plan;
  return true;
}

HessianScatter TangentAssembler::scatter(int index) const {
  VP_CHECK(index >= 0 && index < static_cast<int>(scatter_weights_.size()),
           "scatter() without a matching begin_scatter()");
  HessianScatter destination;
  destination.values = scatter_values_;
  destination.slots = plan_slots_.data() + plan_begins_[index];
  destination.weight = scatter_weights_[index];
  return destination;
}

}  // namespace valveplan::fem
