// Assembly of the model's terms over the free DOFs.
#include "fem/solver/model_problem.hpp"

#include <chrono>
#include <cmath>
#include <limits>

namespace valveplan::fem {
namespace {

// Restricts a full-size gradient to the free DOFs.
void gather_free(const Model& model, const VectorXd& full, VectorXd* free) {
  const auto& dofs = model.free_dofs();
  for (size_t i = 0; i < dofs.size(); ++i) (*free)[i] = full[dofs[i]];
}

}  // namespace

ModelProblem::ModelProblem(const Model& model, double time, std::vector<const EnergyTerm*> extra,
                           TangentAssembler* assembler, Timings* timings)
    : model_(model),
      time_(time),
      extra_(std::move(extra)),
      assembler_(assembler),
      timings_(timings) {
  symmetric_ = model_.all_active_conservative();
  for (const EnergyTerm* term : extra_)
    if (!term->is_conservative()) symmetric_ = false;
}

double ModelProblem::evaluate(const VectorXd& y, VectorXd* residual, SparseMatrix* tangent) const {
  return evaluate(y, residual, tangent, nullptr);
}

double ModelProblem::evaluate(const VectorXd& y, VectorXd* residual, SparseMatrix* tangent,
                              EnergyParts* parts) const {
  using Clock = std::chrono::steady_clock;
  const VectorXd x = model_.full_state(y, time_);
  const int n = model_.dof_count();
  VectorXd full_gradient, term_gradient;
  if (residual) {
    full_gradient = VectorXd::Zero(n);
    term_gradient.resize(n);
  }
  std::vector<TangentAssembler::Contribution> terms;
  for (const auto& entry : model_.terms()) {
    if (!entry.active) continue;
    const double weight = model_.term_weight(entry, time_);
    if (weight != 0.0) terms.push_back({entry.term.get(), weight});
  }
  const size_t model_terms = terms.size();  // the extra terms follow
  for (const EnergyTerm* term : extra_) terms.push_back({term, 1.0});
  VectorXd nonconservative_gradient;
  if (parts) {
    *parts = EnergyParts{};
    if (residual) nonconservative_gradient = VectorXd::Zero(n);
  }

  TangentAssembler local_assembler;
  TangentAssembler& assembler = assembler_ ? *assembler_ : local_assembler;
  // Fast path: terms send Hessian values straight into *tangent; mixed path: the
  // fixed-pattern terms do so into the assembler, the others build triplets (see
  // TangentAssembler).
  const bool scatter = tangent && assembler.begin_scatter(terms, model_.free_index(), tangent);
  const bool mixed = tangent && !scatter && assembler.begin_mixed(terms, model_.free_index());
  Triplets* buffer = nullptr;
  if (tangent && !scatter) {
    if (!mixed) assembler.begin();
    buffer = &assembler.triplets();
  }
  double value = 0.0;
  int scattered = 0;  // terms sent through scatter() so far
  for (size_t k = 0; k < terms.size(); ++k) {
    const EnergyTerm& term = *terms[k].term;
    const double weight = terms[k].weight;
    if (residual) term_gradient.setZero();
    const size_t begin = buffer ? buffer->size() : 0;
    const auto start = Clock::now();
    VectorXd* gradient = residual ? &term_gradient : nullptr;
    const bool through_plan = scatter || (mixed && term.has_fixed_hessian_pattern());
    const double v = through_plan
                         ? term.evaluate_scatter(x, gradient, assembler.scatter(scattered++))
                         : term.evaluate(x, gradient, buffer);
    if (timings_)
      timings_->term_seconds[std::string(term.name())] +=
          std::chrono::duration<double>(Clock::now() - start).count();
    if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();
    value += weight * v;
    if (residual) full_gradient += weight * term_gradient;
    if (parts && k < model_terms) {
      if (term.is_conservative()) {
        parts->conservative += weight * v;
        if (term.has_iterate_filter()) parts->filtered += weight * v;
      } else if (residual) {
        nonconservative_gradient += weight * term_gradient;
      }
    }
    if (buffer && weight != 1.0)
      for (size_t t = begin; t < buffer->size(); ++t) {
        const Triplet& triplet = (*buffer)[t];
        (*buffer)[t] = Triplet(triplet.row(), triplet.col(), weight * triplet.value());
      }
  }

  if (residual) {
    residual->resize(size());
    gather_free(model_, full_gradient, residual);
    if (parts) {
      parts->nonconservative.resize(size());
      gather_free(model_, nonconservative_gradient, &parts->nonconservative);
    }
  }
  if (buffer) {
    const auto start = Clock::now();
    if (mixed)
      assembler.assemble_mixed(model_.free_index(), size(), tangent);
    else
      assembler.assemble(model_.free_index(), size(), tangent);
    if (timings_)
      timings_->sparse_assembly_seconds +=
          std::chrono::duration<double>(Clock::now() - start).count();
  }
  if (timings_) ++timings_->evaluations;
  return value;
}

double ModelProblem::filtered_energy(const VectorXd& y) const {
  const VectorXd x = model_.full_state(y, time_);
  double value = 0.0;
  for (const auto& entry : model_.terms()) {
    if (!entry.active || !entry.term->has_iterate_filter()) continue;
    const double weight = model_.term_weight(entry, time_);
    if (weight == 0.0) continue;
    const auto start = std::chrono::steady_clock::now();
    value += weight * entry.term->evaluate(x, nullptr, nullptr);
    if (timings_)
      timings_->term_seconds[std::string(entry.term->name())] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return value;
}

double ModelProblem::max_step(const VectorXd& y0, const VectorXd& y1) const {
  const auto start = std::chrono::steady_clock::now();
  const VectorXd x0 = model_.full_state(y0, time_);
  const VectorXd x1 = model_.full_state(y1, time_);
  double limit = 1.0;
  const auto limit_of = [&](const EnergyTerm& term) {
    const auto term_start = std::chrono::steady_clock::now();
    limit = std::min(limit, term.max_step(x0, x1));
    if (timings_)
      timings_->term_step_limit_seconds[std::string(term.name())] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - term_start).count();
  };
  for (const auto& entry : model_.terms())
    if (entry.active) limit_of(*entry.term);
  for (const EnergyTerm* term : extra_) limit_of(*term);
  if (timings_)
    timings_->step_limit_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return limit;
}

double ModelProblem::force_scale(const VectorXd& y) const {
  const VectorXd x = model_.full_state(y, time_);
  const int n = model_.dof_count();
  VectorXd g(n);
  double scale = 0.0;
  for (const auto& entry : model_.terms()) {
    if (!entry.active) continue;
    const double w = model_.term_weight(entry, time_);
    if (w == 0.0) continue;
    g.setZero();
    entry.term->evaluate(x, &g, nullptr);
    scale += std::abs(w) * g.norm();
  }
  return scale;
}

}  // namespace valveplan::fem
