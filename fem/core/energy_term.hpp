// The one abstraction of the forward model: an additive term of the total potential
// (STYLE.md "The shapes to use"). The solver minimizes the weighted sum of terms, with
// weights set from load curves outside the terms.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/core/types.hpp"

namespace valveplan::fem {

/// Where a term sends its Hessian values on the assembly fast path (see
/// EnergyTerm::evaluate_scatter): the k-th triplet that evaluate() would append is added,
/// times `weight`, to values[slots[k]], or dropped when slots[k] < 0 (an eliminated DOF).
/// Built by the tangent assembler from the term's triplet sequence; not owned.
struct HessianScatter {
  double* values = nullptr;
  const int* slots = nullptr;
  double weight = 1.0;
  void add(std::size_t k, double value) const {
    const int slot = slots[k];
    if (slot >= 0) values[slot] += weight * value;
  }
};

/// The Hessian pattern of a term with a fixed pattern, as dense blocks: block b couples the
/// DOFs dofs[offsets[b]] .. dofs[offsets[b + 1] - 1], and evaluate() appends, block after
/// block, the m^2 triplets (dofs[r], dofs[c]) of a block of m DOFs, c-major (for c, for r).
struct HessianBlocks {
  std::vector<std::size_t> offsets{0};
  std::vector<int> dofs;
  template <std::size_t M>
  void add(const std::array<int, M>& block) {
    dofs.insert(dofs.end(), block.begin(), block.end());
    offsets.push_back(dofs.size());
  }
  std::size_t count() const { return offsets.size() - 1; }
};

/// What a term keeps between accepted states (EnergyTerm::history), in a layout of the
/// term's own; empty for a term that keeps nothing.
struct TermHistory {
  std::vector<double> reals;
  std::vector<int> integers;
  /// name() of the term it came from (Model::history records it, and Model::restore_history
  /// refuses it for a term of another name); empty when not recorded.
  std::string term;
  bool empty() const { return reals.empty() && integers.empty(); }
};

/// One additive term E(x) of the total potential. x holds all DOFs [mm, rad] of the model
/// (3 per mesh node first, then any extra DOFs such as rigid bodies).
///
/// A non-conservative term (follower pressure) is allowed: it reports
/// is_conservative() == false, adds its true residual contribution (minus the generalized
/// force) into *grad and the exact (possibly non-symmetric) Jacobian of that residual into
/// *hess, and returns as value a surrogate potential used only as a line-search merit.
class EnergyTerm {
 public:
  virtual ~EnergyTerm() = default;
  virtual std::string_view name() const = 0;
  /// E(x); adds dE/dx into *grad and d2E/dx2 triplets into *hess when non-null.
  /// Returns +inf where x is inadmissible (inverted element). Thread-safe, no scratch members.
  virtual double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const = 0;
  /// Largest step fraction in (0, 1] that keeps x0 -> x1 admissible (contact tunnelling).
  virtual double max_step(const VectorXd& /*x0*/, const VectorXd& /*x1*/) const { return 1.0; }
  /// Called once per accepted state (contact pairs, sticky captures).
  virtual void update_state(const VectorXd& /*x*/) {}
  /// Within an increment, before the residual at a trial iterate x (not an equilibrium) is
  /// evaluated: filters that follow the configuration (contact pairs admitted by the
  /// normal test at x). revert_iterate() undoes the last call (the trial was rejected);
  /// restart_increment() undoes all since update_state (the increment is retried).
  virtual bool update_iterate(const VectorXd& /*x*/) { return false; }
  virtual void revert_iterate() {}
  virtual void restart_increment() {}
  /// True when update_iterate can change the energy this term gives at a state (contact
  /// pairs admitted at an iterate): the energy step control then re-evaluates it at the
  /// iterate to compare the two states under the same filter (protocol.cpp).
  virtual bool has_iterate_filter() const { return false; }
  /// What the last accepted state was solved under that update_state cannot form again
  /// from a state alone (the contact pair filter with its admissions, hinge angles unwrapped
  /// past pi), so that a later run can start from that state as the equilibrium it was
  /// (SimulationStart::history). Empty by default.
  virtual TermHistory history() const { return {}; }
  /// Takes a history() of a term built from the same mesh and parameters in place of what
  /// update_state formed. Throws ConfigError ("start.history") when it does not fit; this
  /// default accepts only an empty one.
  virtual void restore_history(const TermHistory& history) {
    if (!history.empty())
      throw ConfigError("start.history", "term '" + std::string(name()) + "' keeps no history");
  }
  /// False for follower loads: then value() is only a merit surrogate (see class comment).
  virtual bool is_conservative() const { return true; }

  /// True when the (row, column) sequence of the triplets evaluate() appends is the same at
  /// every x (stencils fixed at construction), so that an assembler can map the k-th triplet
  /// to its place in the compressed tangent once and for all.
  virtual bool has_fixed_hessian_pattern() const { return false; }
  /// Appends the blocks of that pattern (see HessianBlocks) to *blocks. Required of every
  /// term whose has_fixed_hessian_pattern() is true; the default throws std::logic_error.
  virtual void hessian_blocks(HessianBlocks* /*blocks*/) const {
    throw std::logic_error(std::string(name()) + ": fixed Hessian pattern without its blocks");
  }
  /// As evaluate(x, grad, hess), but each Hessian triplet's value goes to `hess` (k counted
  /// in evaluate()'s order) instead of being appended; no triplet is built. Only meaningful
  /// when has_fixed_hessian_pattern(). The values sent are unspecified when +inf is returned.
  /// This default builds the triplets and sends their values; terms override it to skip them.
  virtual double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                  const HessianScatter& hess) const {
    Triplets triplets;
    const double value = evaluate(x, grad, &triplets);
    for (std::size_t k = 0; k < triplets.size(); ++k) hess.add(k, triplets[k].value());
    return value;
  }
};

}  // namespace valveplan::fem
