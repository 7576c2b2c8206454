// A model: the energy terms with their load-curve weights, activation groups, and the DOF
// constraints (fixed or prescribed by a load curve), over a full DOF vector whose
// reference values are given. Terms are shared, immutable during a solve; the model is
// one per run (cheap to build again) and holds no global state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/solver/load_curve.hpp"

namespace valveplan::fem {

class Model {
 public:
  /// `reference` = full DOF vector at the reference state [mm, rad].
  explicit Model(VectorXd reference);

  /// Registers a load curve; returns its index.
  int add_curve(LoadCurve curve);
  /// Adds a term scaled by weight * curve(t) (curve < 0: constant weight), in `group`
  /// (used to switch terms on and off per step).
  void add_term(std::shared_ptr<EnergyTerm> term, double weight, int curve, std::string group);
  /// Constrains DOF `dof` to reference + displacement * curve(t) (curve < 0: fixed at the
  /// reference + displacement). A DOF constrained twice keeps the last constraint.
  void constrain(int dof, double displacement, int curve);
  /// One DOF constraint, as constrain() takes it.
  struct DofConstraint {
    int dof = 0;
    double displacement = 0.0;
    int curve = -1;
  };
  /// constrain() for each entry in order, renumbering the free DOFs once.
  void constrain(const std::vector<DofConstraint>& constraints);
  /// Switches every term of `group` on or off.
  void set_group_active(const std::string& group, bool active);

  int dof_count() const { return static_cast<int>(reference_.size()); }
  int free_count() const { return static_cast<int>(free_dofs_.size()); }
  const VectorXd& reference() const { return reference_; }
  /// free index of each full DOF, -1 if constrained.
  const std::vector<int>& free_index() const { return free_index_; }
  const std::vector<int>& free_dofs() const { return free_dofs_; }

  /// Full state at time t from the free values y (constrained DOFs from their curves, plus
  /// the constraint offsets when set).
  VectorXd full_state(const VectorXd& y, double t) const;
  /// Offsets [mm, rad] added to the constrained DOFs' values (a full DOF vector; the free
  /// DOFs' entries are not used; empty = none): the supports of a start state on their way
  /// to the scenario's (run_support_transition). Throws std::logic_error for another size.
  void set_constraint_offsets(VectorXd offsets);
  /// Free part of a full state.
  VectorXd free_part(const VectorXd& x) const;

  struct TermEntry {
    std::shared_ptr<EnergyTerm> term;
    double weight = 1.0;
    int curve = -1;
    std::string group;
    bool active = true;
  };
  const std::vector<TermEntry>& terms() const { return terms_; }
  double term_weight(const TermEntry& entry, double t) const;
  bool all_active_conservative() const;
  /// Notifies every term of an accepted state (contact pair lists, sticky captures).
  void update_state(const VectorXd& x);
  /// EnergyTerm::update_iterate, revert_iterate and restart_increment of the active terms.
  bool update_iterate(const VectorXd& x);  ///< whether any term's filter changed
  void revert_iterate();
  void restart_increment();
  /// EnergyTerm::history of every term, active or not, in the order they were added.
  std::vector<TermHistory> history() const;
  /// EnergyTerm::restore_history of every term from a history() of a model built from the
  /// same scenario and mesh. Throws ConfigError ("start.history") for another term count, a
  /// history recorded from a term of another name (TermHistory::term), or a term's history
  /// that does not fit.
  void restore_history(const std::vector<TermHistory>& history);

 private:
  void add_constraint(int dof, double displacement, int curve);
  void rebuild_index();
  struct Constraint {
    int dof;
    double displacement;
    int curve;
  };
  VectorXd reference_;
  std::vector<LoadCurve> curves_;
  std::vector<TermEntry> terms_;
  std::vector<Constraint> constraints_;
  std::vector<int> constraint_of_dof_;  // index into constraints_, -1 if free
  std::vector<int> free_index_;
  std::vector<int> free_dofs_;
  VectorXd constraint_offsets_;  // empty = none
};

}  // namespace valveplan::fem
