// The Problem Newton solves at one pseudo-time: the weighted sum of the model's active
// terms (plus optional extra terms such as pseudo-inertia) as a function of the free DOFs.
// Constrained DOFs are eliminated: their rows and columns are dropped from the tangent.
#pragma once

#include <vector>

#include "fem/solver/model.hpp"
#include "fem/solver/problem.hpp"
#include "fem/solver/tangent_assembler.hpp"
#include "fem/solver/timings.hpp"

namespace valveplan::fem {

class ModelProblem : public Problem {
 public:
  /// `extra` terms are added with weight 1 (not owned; must outlive the problem).
  /// `assembler`, when non-null, is the workspace that keeps the triplet buffer and the
  /// tangent's scatter plan between evaluations; `timings`, when non-null, accumulates
  /// evaluation times. With either, evaluate() is not thread-safe (one problem per thread).
  ModelProblem(const Model& model, double time, std::vector<const EnergyTerm*> extra = {},
               TangentAssembler* assembler = nullptr, Timings* timings = nullptr);

  int size() const override { return model_.free_count(); }
  double evaluate(const VectorXd& y, VectorXd* residual, SparseMatrix* tangent) const override;

  /// What the energy step control needs of an evaluation besides the residual and tangent.
  struct EnergyParts {
    /// Energy of the model's conservative terms (the extra terms left out) [N mm].
    double conservative = 0.0;
    /// The part of `conservative` from terms with an iterate filter [N mm].
    double filtered = 0.0;
    /// The non-conservative model terms' residual contribution on the free DOFs (minus
    /// their forces) [N]; filled when a residual is asked for.
    VectorXd nonconservative;
  };
  /// evaluate(), and the parts into *parts when non-null.
  double evaluate(const VectorXd& y, VectorXd* residual, SparseMatrix* tangent,
                  EnergyParts* parts) const;
  /// Energy of the active model terms with an iterate filter at y, under their current
  /// filters [N mm].
  double filtered_energy(const VectorXd& y) const;
  double max_step(const VectorXd& y0, const VectorXd& y1) const override;
  bool is_symmetric() const override { return symmetric_; }

  /// Sum over active terms of the norm of each term's weighted gradient over all DOFs
  /// (reactions included) at y: the scale of the forces in balance, used to make the
  /// residual tolerance relative [N].
  double force_scale(const VectorXd& y) const;
  double time() const { return time_; }

 private:
  const Model& model_;
  double time_;
  std::vector<const EnergyTerm*> extra_;
  bool symmetric_;
  TangentAssembler* assembler_;
  Timings* timings_;
};

}  // namespace valveplan::fem
