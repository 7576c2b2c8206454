// Model DOF constraints: constraining a list at once is constrain() for each entry in
// order (the last constraint of a DOF wins), with the same free numbering and states;
// constraint offsets move the constrained DOFs only.
#include <gtest/gtest.h>

#include "fem/solver/model.hpp"

namespace valveplan::fem {
namespace {

TEST(ModelConstraints, ListEqualsOneByOne) {
  const VectorXd reference = VectorXd::LinSpaced(12, 0.0, 11.0);
  Model one_by_one(reference), at_once(reference);
  const int ramp = one_by_one.add_curve(LoadCurve::ramp());
  at_once.add_curve(LoadCurve::ramp());
  const std::vector<Model::DofConstraint> constraints{
      {7, 0.5, ramp}, {2, 0.0, -1}, {7, -1.0, -1}, {11, 2.0, ramp}};
  for (const auto& c : constraints) one_by_one.constrain(c.dof, c.displacement, c.curve);
  at_once.constrain(constraints);

  EXPECT_EQ(at_once.free_index(), one_by_one.free_index());
  EXPECT_EQ(at_once.free_dofs(), one_by_one.free_dofs());
  ASSERT_EQ(at_once.free_count(), 9);
  const VectorXd y = VectorXd::Constant(9, 3.0);
  const VectorXd x = at_once.full_state(y, 0.5);
  EXPECT_EQ(x, one_by_one.full_state(y, 0.5));
  EXPECT_DOUBLE_EQ(x[7], 7.0 - 1.0);          // the last constraint of DOF 7 wins
  EXPECT_DOUBLE_EQ(x[11], 11.0 + 2.0 * 0.5);  // on the ramp at t = 0.5
  EXPECT_DOUBLE_EQ(x[2], 2.0);
  EXPECT_DOUBLE_EQ(x[0], 3.0);
}

TEST(ModelConstraints, OffsetsMoveTheConstrainedDofsOnly) {
  const VectorXd reference = VectorXd::LinSpaced(6, 0.0, 5.0);
  Model model(reference);
  const int ramp = model.add_curve(LoadCurve::ramp());
  model.constrain({{1, 0.0, -1}, {4, 2.0, ramp}});
  const VectorXd y = VectorXd::Constant(4, 9.0);
  const VectorXd plain = model.full_state(y, 0.5);
  model.set_constraint_offsets(VectorXd::Constant(6, 0.25));
  const VectorXd moved = model.full_state(y, 0.5);
  EXPECT_DOUBLE_EQ(moved[1], plain[1] + 0.25);
  EXPECT_DOUBLE_EQ(moved[4], 4.0 + 2.0 * 0.5 + 0.25);
  for (int d : {0, 2, 3, 5}) EXPECT_EQ(moved[d], 9.0) << d;  // free: the offsets unused
  EXPECT_EQ(model.free_part(moved), y);
  model.set_constraint_offsets({});
  EXPECT_EQ(model.full_state(y, 0.5), plain);
  EXPECT_THROW(model.set_constraint_offsets(VectorXd::Zero(5)), std::logic_error);
}

}  // namespace
}  // namespace valveplan::fem
