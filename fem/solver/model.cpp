// Model: terms, weights, activation and DOF constraints.
#include "fem/solver/model.hpp"

#include <utility>

#include "fem/core/check.hpp"

namespace valveplan::fem {

Model::Model(VectorXd reference)
    : reference_(std::move(reference)), constraint_of_dof_(reference_.size(), -1) {
  rebuild_index();
}

int Model::add_curve(LoadCurve curve) {
  curves_.push_back(std::move(curve));
  return static_cast<int>(curves_.size()) - 1;
}

void Model::add_term(std::shared_ptr<EnergyTerm> term, double weight, int curve,
                     std::string group) {
  VP_CHECK(term != nullptr, "null term");
  VP_CHECK(curve < static_cast<int>(curves_.size()), "unknown curve index");
  terms_.push_back({std::move(term), weight, curve, std::move(group), true});
}

void Model::add_constraint(int dof, double displacement, int curve) {
  VP_CHECK(dof >= 0 && dof < dof_count(), "constrained DOF out of range");
  VP_CHECK(curve < static_cast<int>(curves_.size()), "unknown curve index");
  if (constraint_of_dof_[dof] >= 0) {
    constraints_[constraint_of_dof_[dof]] = {dof, displacement, curve};
  } else {
    constraint_of_dof_[dof] = static_cast<int>(constraints_.size());
    constraints_.push_back({dof, displacement, curve});
  }
}

void Model::constrain(int dof, double displacement, int curve) {
  add_constraint(dof, displacement, curve);
  rebuild_index();
}

void Model::constrain(const std::vector<DofConstraint>& constraints) {
  for (const DofConstraint& c : constraints) add_constraint(c.dof, c.displacement, c.curve);
  rebuild_index();
}

void Model::set_group_active(const std::string& group, bool active) {
  for (auto& entry : terms_)
    if (entry.group == group) entry.active = active;
}

void Model::rebuild_index() {
  free_index_.assign(reference_.size(), -1);
  free_dofs_.clear();
  for (int d = 0; d < dof_count(); ++d) {
    if (constraint_of_dof_[d] >= 0) continue;
    free_index_[d] = static_cast<int>(free_dofs_.size());
    free_dofs_.push_back(d);
  }
}

VectorXd Model::full_state(const VectorXd& y, double t) const {
  VP_CHECK(y.size() == free_count(), "free vector size mismatch");
  VectorXd x = reference_;
  for (int i = 0; i < free_count(); ++i) x[free_dofs_[i]] = y[i];
  for (const auto& c : constraints_) {
    const double scale = c.curve >= 0 ? curves_[c.curve].value(t) : 1.0;
    x[c.dof] = reference_[c.dof] + c.displacement * scale;
    if (constraint_offsets_.size() > 0) x[c.dof] += constraint_offsets_[c.dof];
  }
  return x;
}

void Model::set_constraint_offsets(VectorXd offsets) {
  VP_CHECK(offsets.size() == 0 || offsets.size() == dof_count(),
           "constraint offsets of the wrong size");
  constraint_offsets_ = std::move(offsets);
}

VectorXd Model::free_part(const VectorXd& x) const {
  VectorXd y(free_count());
  for (int i = 0; i < free_count(); ++i) y[i] = x[free_dofs_[i]];
  return y;
}

double Model::term_weight(const TermEntry& entry, double t) const {
  return entry.weight * (entry.curve >= 0 ? curves_[entry.curve].value(t) : 1.0);
}

bool Model::all_active_conservative() const {
  for (const auto& entry : terms_)
    if (entry.active && !entry.term->is_conservative()) return false;
  return true;
}

void Model::update_state(const VectorXd& x) {
  for (auto& entry : terms_)
    if (entry.active) entry.term->update_state(x);
}

bool Model::update_iterate(const VectorXd& x) {
  bool changed = false;
  for (auto& entry : terms_)
    if (entry.active) changed = entry.term->update_iterate(x) || changed;
  return changed;
}

void Model::revert_iterate() {
  for (auto& entry : terms_)
    if (entry.active) entry.term->revert_iterate();
}

void Model::restart_increment() {
  for (auto& entry : terms_)
    if (entry.active) entry.term->restart_increment();
}

std::vector<TermHistory> Model::history() const {
  std::vector<TermHistory> result;
  result.reserve(terms_.size());
  for (const auto& entry : terms_) {
    result.push_back(entry.term->history());
    result.back().term = entry.term->name();
  }
  return result;
}

void Model::restore_history(const std::vector<TermHistory>& history) {
  if (history.size() != terms_.size())
    throw ConfigError("start.history",
                      "the start was solved with " + std::to_string(history.size()) +
                          " energy terms and this model has " + std::to_string(terms_.size()) +
                          ": a warm start needs the same terms (contact, barrier, springs, "
                          "loads)");
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const std::string_view name = terms_[k].term->name();
    if (!history[k].term.empty() && history[k].term != name)
      throw ConfigError("start.history", "energy term " + std::to_string(k) + " of the start is '" +
                                             history[k].term + "' and this model's is '" +
                                             std::string(name) +
                                             "': a warm start needs the same terms in the "
                                             "same order");
  }
  for (std::size_t k = 0; k < terms_.size(); ++k) terms_[k].term->restore_history(history[k]);
}

}  // namespace valveplan::fem
