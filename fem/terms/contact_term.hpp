// The contact energy term between shell surfaces (DESIGN.md §3): the Kamensky potential
// (fem/terms/contact_potential.hpp) summed over pairs of Gauss points of one or more
// surfaces, with the pair exclusions of FEBio's contact potential interface, a hash-grid
// broad phase (fem/terms/spatial_hash.hpp, cell R_out over the current Gauss points,
// rebuilt at every call), an anti-tunnelling step limit and a per-Gauss-point traction
// output for the contact-area metric.
//
// Energy. Each surface element carries Gauss points i with current position
// x_i = sum_a N_a(xi_i) x_a and weight w_i = (Gauss weight) x (reference area Jacobian
// |dX/dxi x dX/deta|) [mm^2]; quad4 uses the 2 x 2 Gauss rule (weights 1), tri3 the 3-point
// interior rule (points (1/6, 1/6), (2/3, 1/6), (1/6, 2/3), weights 1/6, i.e. a third of
// the area each), so a tri pair has 6 points where the quad it splits has 4: the point
// spacing, which sets how smoothly the short-range barrier is integrated, stays close.
//   E(x) = sum_{admissible pairs i<j} w_i w_j Phi(|x_i - x_j|).
// With d = x_i - x_j = B x (B = [N_a(xi_i) I3 for the nodes of i, -N_b(xi_j) I3 for the
// nodes of j]), r = |d|, d^ = d / r:
//   dE/dx   = sum w_i w_j B^T Phi'(r) d^
//   d2E/dx2 = sum w_i w_j B^T [Phi''(r) d^ d^T + Phi'(r) / r (I - d^ d^T)] B   (exact).
// Reference weights keep the energy a plain sum (FEBio multiplies by the current area
// Jacobian in the force and leaves it out of the stiffness).
//
// Admissible pairs. A pair (i, j) is skipped when
//  1. both points lie in one element, or their elements share a node;
//  2. both lie on one surface and self contact is off;
//  3. their REFERENCE distance |X_i - X_j| is below the mesh size, taken per pair as the
//     longer of the two elements' longest reference edges (neighbours on one surface);
//  4. the normal test fails. A pair of points faces when |d^ . n_i| >= w_tol and
//     |d^ . n_j| >= w_tol, d^ the unit pair direction and n the unit normals (FEBio tests
//     the primary point's normal alone; no surface is primary here, so both). Two
//     selections (ContactParameters::selection):
//     - points (the default): the pair itself faces at the last ACCEPTED state
//       (update_state; the reference configuration until the first call), whatever its
//       distance, or was admitted at an iterate of the current increment (update_iterate:
//       within R_out and facing there);
//     - elements, as FEBio's FEContactPotential::Update: the two points' elements are an
//       admitted element pair, i.e. some pair of their points passing rules 1-3 faced
//       within R_out at the accepted state or at an iterate of the increment. Every pair of
//       points of an admitted element pair then counts, oblique ones too.
// Judged at the accepted state alone, the filter is a fixed function during an increment
// (E is C^2 there, Newton sees no switch), but a pair that fails it there and comes to
// face the other sheet within the increment (sheets millimetres apart and offset closing
// to 0.3 mm) would be ignored by the energy and the step limit: the sheets closed in
// unopposed. So the solver calls update_iterate at each trial iterate, which admits such
// pairs for the rest of the increment, one way (refreshing both ways at every iterate
// cycled: pairs at the cone's edge flipping; FEBio selects anew at every iteration);
// revert_iterate undoes the last call when the trial is rejected, and restart_increment
// all of them when the increment is retried. E then changes only at iterates that admit
// pairs (the pseudo-transient loop accepts such a step whatever its residual growth). A
// static Newton solve, which has no trial iterates, is solved again from its solution
// while that admits pairs (protocol.cpp).
// The two selections compared (2026-12-21). Point pairs sit on the cone's edge wherever
// sheets touch: at 0.3 mm apart, points 0.4 mm apart along the sheets have |d^ . n| ~ 0.6,
// so as the sheets slide, pairs cross into the cone and are admitted at almost every
// iterate of a closure (98 of the 110 steps of the prolapse's second increment), the
// residual jumping with them; an element pair is admitted once, at its first facing pair.
// Element selection (`valveplan-bench-closure --samples 3`, default mesh): prolapse
// 215 / 276 / 320 pseudo-transient steps against 307 / 334 / 365, normal 263 / 289 / 333
// against 344 / 382 / 496, CA +8-10 % (the oblique pairs of admitted elements press too),
// ROA and S1 p95 within the path scatter. But the dilated valve's CA, all of it in the
// commissural folds, then changes by +11.6 % from the 1 mm to the 0.75 mm mesh (median of
// three paths each; +5.1 % with point pairs), beyond the 10 % the mesh-convergence check
// allows, so points stay the default.
//
// Assembly and threads: evaluate() runs OpenMP over surface elements (one thread below
// 512 elements). Each element visits every admissible partner of its own Gauss points and
// adds the gradient rows of its own nodes, the (own, own) Hessian blocks from all partners,
// and the (own, partner) blocks with their transposes for partners in elements of higher
// index; the energy counts each pair once, from the lower element. Per-thread triplet
// buffers are merged in thread order and per-element gradients scattered serially, so the
// result is reproducible for a given thread count. The Hessian holds one 3 x 3 block per
// node pair within about R_out + element size, emitted once per element touching the row
// node (about 1,200-2,200 triplets per quad at R_out / h = 2-4). No member is written by
// const methods.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"
#include "fem/terms/contact_potential.hpp"
#include "fem/terms/spatial_hash.hpp"

namespace valveplan::fem {

/// One contact Gauss point (reference data).
struct ContactGaussPoint {
  int element = -1;                        ///< index into Mesh::shells
  int surface = -1;                        ///< index of its contact surface (constructor order)
  double weight = 0.0;                     ///< w = Gauss weight x reference area Jacobian [mm^2]
  Vec3 reference_position = Vec3::Zero();  ///< X_i [mm]
};

/// Contact traction at one Gauss point at a state x (for the contact-area metric).
struct ContactPointTraction {
  int element = -1;             ///< index into Mesh::shells
  int surface = -1;             ///< contact surface index
  double reference_area = 0.0;  ///< the Gauss point's weight w_i [mm^2]
  double area = 0.0;            ///< current area: Gauss weight x current Jacobian [mm^2]
  /// t_i = sum_j f(r_ij) d^_ij w_j [MPa]: force on the point per its own (reference) area,
  /// d^_ij pointing from the partner j to i (repulsive f > 0 pushes i away from j).
  Vec3 traction = Vec3::Zero();
  double magnitude = 0.0;  ///< |t_i| [MPa]; 0 exactly when no pair is within R_out
};

/// An interacting pair at a state: Gauss point indices (into gauss_points()) and distance.
struct ContactPair {
  int first = -1;  ///< Gauss point in the element of lower index
  int second = -1;
  double distance = 0.0;  ///< |x_first - x_second| [mm], < R_out
};

class ContactTerm final : public EnergyTerm {
 public:
  /// Fraction eta of max_step's rules (see max_step).
  static constexpr double step_distance_fraction = 0.5;
  /// Default skin of the candidate list, as a fraction of R_out (see CandidateList): the
  /// list then reaches 2 R_out, within the mesh size of the valves (so pairs on one sheet
  /// stay excluded). Prolapse closure, time per pseudo-transient step: 0.24 s at 0.2,
  /// 0.18 s at 0.5 and at 1.0 (two runs at a time on the 2-core machine).
  static constexpr double candidate_skin_fraction = 0.5;

  /// `surfaces`: lists of indices into mesh.shells (an element in at most one surface);
  /// `self_contact`: whether pairs within one surface count (pairs between different
  /// surfaces always do). Copies what it needs from `mesh`. Throws ConfigError on bad
  /// parameters, unknown or repeated elements, or elements of zero reference area.
  ContactTerm(const Mesh& mesh, const std::vector<std::vector<int>>& surfaces, bool self_contact,
              const ContactParameters& parameters);

  std::string_view name() const override { return "contact"; }

  /// Skin [mm] of the candidate list (see CandidateList); <= 0 turns the list off (every
  /// search then hashes all points). Takes effect at the next update_iterate/update_state.
  void set_candidate_skin(double skin);
  /// Whether the candidate list covers state x (the searches at x then use it).
  bool candidates_cover(const VectorXd& x) const;

  /// E(x) [N mm] (see the file comment); +inf if two interacting points coincide or x is
  /// not finite at a Gauss point. x.size() >= 3 x mesh node count (extra DOFs ignored);
  /// *grad, when given, has x.size() entries.
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;

  /// Largest alpha in (0, 1] such that the step x0 -> x0 + alpha (x1 - x0) does not tunnel.
  /// Gauss points move linearly in alpha: d(t) = d0 + t D for each pair. Candidates are the
  /// admissible pairs whose distance falls below R_out somewhere on the step, found with
  /// the broad phase on step midpoints: min_t |d(t)| < R_out implies
  /// |d(1/2)| < R_out + (m_i + m_j) / 2, m the Gauss points' displacements over the step;
  /// the pairs of points within the candidate list's skin at both ends come from the list
  /// when at most 10 % are not, and those 10 % search the grid; otherwise the 90 % slowest
  /// points share a grid of cell R_out + their largest m, the others search with radii
  /// from their own m (see the source). For each candidate, alpha is
  /// capped so that
  ///  (a) |d(t)| stays >= eta min(|d0|, R_out) (no pair closes more than half its gap,
  ///      counted from R_out for pairs that start out of range), and
  ///  (b) if d(t) . n changes sign over the step for n = n_j or n_i (unit normals at x0)
  ///      at a time t_c where |d(t_c)| < R_out, i.e. a point crosses the other point's
  ///      tangent plane near it, the step stops at eta t_c (its normal gap at most halves),
  ///      for pairs that face that plane at x0 (|d0^ . n| >= w_tol, the normal test's
  ///      cone; an oblique pair, e.g. a free edge touching a leaflet edge-on, crosses the
  ///      edge's own tangent plane sideways, and capping it would stall Newton as g0 -> 0),
  /// with eta = step_distance_fraction = 1/2. Tangential sliding at constant gap gets 1.
  /// Limited are the admissible pairs and those that pass rules 1-3 and face each other
  /// (the normal test) at x0 or at x1, which update_iterate would admit once within R_out;
  /// others are not. The normals are not rotated along the step, so (b) is a heuristic, not a
  /// continuous collision test. Cost grows with the point density in balls of radius
  /// R_out + m: a trial step that moves most points far (m >> R_out) approaches the
  /// O(n^2) search; a few fast points only cost their own queries.
  double max_step(const VectorXd& x0, const VectorXd& x1) const override;

  /// Takes x as the accepted state of rule 4 (its positions and normals; with element
  /// selection its element pairs), dropping the admissions of the iterates before it.
  void update_state(const VectorXd& x) override;
  /// Admits for the rest of the increment the pairs (points or elements) that face within
  /// R_out at x and did not pass rule 4; whether any were new.
  bool update_iterate(const VectorXd& x) override;
  void revert_iterate() override;
  void restart_increment() override;
  bool has_iterate_filter() const override { return true; }
  /// The filter the last accepted state was solved under (its increment's start state's
  /// positions and normals, and every unit pair admitted up to its convergence), which
  /// update_state replaced by the one formed at that state: reals = the 3 n positions then
  /// the 3 n normals (n Gauss points), integers = the selection (0 points, 1 elements) then
  /// the admitted unit pairs (a, b) in admission order. Before any update_state, the
  /// reference's.
  TermHistory history() const override;
  /// Takes that filter as the current one, its admissions kept through restart_increment
  /// (as those of an accepted state), so that the state it was solved under is again in
  /// balance. Throws ConfigError ("start.history") for a history of another size,
  /// selection, or unit out of range.
  void restore_history(const TermHistory& history) override;

  const ContactPotential& potential() const { return potential_; }
  bool self_contact() const { return self_contact_; }
  const std::vector<ContactGaussPoint>& gauss_points() const { return gauss_points_; }

  /// Current Gauss-point positions x_i [mm] at state x, in gauss_points() order.
  std::vector<Vec3> gauss_point_positions(const VectorXd& x) const;
  /// Per Gauss point (gauss_points() order), its traction at state x, summed over its
  /// admissible pairs within R_out.
  std::vector<ContactPointTraction> contact_tractions(const VectorXd& x) const;
  /// Admissible pairs closer than R_out at state x, sorted by (first, second).
  std::vector<ContactPair> active_pairs(const VectorXd& x) const;
  /// Whether Gauss points i and j (indices into gauss_points()) pass exclusion rules 1-4
  /// of the file comment at the current accepted state and admissions, whatever their
  /// distance.
  bool admissible_pair(int i, int j) const;

 private:
  struct Element {
    std::array<int, 4> nodes{-1, -1, -1, -1};
    int node_count = 0;
    int surface = -1;
    double size = 0.0;    ///< longest reference edge [mm]
    int first_point = 0;  ///< its Gauss points are [first_point, first_point + count)
    int point_count = 0;
  };
  struct PointShape {
    std::array<double, 4> value{};  ///< N_a at the point
    std::array<double, 4> d_xi{};   ///< dN_a/dxi
    std::array<double, 4> d_eta{};  ///< dN_a/deta
    double gauss_weight = 0.0;      ///< weight of the rule in parent coordinates
  };

  Vec3 position(const VectorXd& x, int point) const;
  Vec3 tangent_cross(const VectorXd& x, int point) const;  ///< x_xi x x_eta (unnormalized)
  std::vector<Vec3> gauss_point_normals(const VectorXd& x) const;
  bool admissible(int i, int j) const;  ///< admissible_pair without the range check
  bool passes_exclusions(int i, int j) const;  ///< rules 1-3 (all but the normal test)
  /// The normal test for the pair direction d and the two points' unit normals.
  bool faces(const Vec3& d, const Vec3& n_i, const Vec3& n_j) const;
  /// Rule 4 (either selection; see the file comment).
  bool passes_filter(int i, int j) const;
  /// Whether units a and b (Gauss points, or with element selection elements) were
  /// admitted as a pair.
  bool admitted(int a, int b) const;
  /// Admits every pair of units not yet passing rule 4 that has a pair of points within
  /// R_out at positions y passing rules 1-3 and the normal test with these unit normals.
  void admit_facing_pairs(const std::vector<Vec3>& y, const std::vector<Vec3>& normals);
  void check_size(const VectorXd& x) const;

  ContactPotential potential_;
  ContactPairSelection selection_;
  bool self_contact_;
  int mesh_node_count_;
  std::vector<Element> elements_;
  std::vector<int> point_element_;  ///< Gauss point -> index into elements_
  std::vector<PointShape> shapes_;  ///< per Gauss point
  std::vector<ContactGaussPoint> gauss_points_;
  std::vector<Vec3> accepted_positions_;  ///< at the last accepted state [mm]
  std::vector<Vec3> accepted_normals_;    ///< unit, at the last accepted state
  /// Per unit (Gauss point, or with element selection element: index into elements_), the
  /// units it was admitted with: at the accepted state (elements only), then at the
  /// iterates of this increment (appended in order).
  std::vector<std::vector<int>> admitted_partners_;
  std::vector<std::pair<int, int>> admitted_log_;  ///< unit pairs (a, b) in admission order
  std::size_t accepted_admissions_ = 0;            ///< of them, those of the accepted state
  std::size_t admitted_before_last_ = 0;           ///< admitted_log_ size before the last call
  /// The filter update_state replaced last (see history()).
  std::vector<Vec3> solved_positions_;
  std::vector<Vec3> solved_normals_;
  std::vector<std::pair<int, int>> solved_log_;

  /// A Verlet list: per Gauss point, every partner that passes the exclusions (rules 1-3,
  /// which depend on the reference only) within R_out + 2 skin at the positions `origin`.
  /// While no point has moved more than the skin from its origin, every pair closer than
  /// R_out is in it, so evaluate() and update_iterate() visit the list instead of a spatial
  /// hash of all points and the exclusion tests of every neighbour on the same sheet; so
  /// does max_step() for the pairs of points within the skin at both ends of the step
  /// (hence along all of it), when at most 10 % of the points are not.
  /// Rebuilt by update_iterate() and update_state() when they find it stale; the const
  /// members only read it and fall back to the hash where it does not cover the state.
  struct CandidateList {
    std::vector<Vec3> origin;
    double skin = 0.0;
    std::vector<int> begin{0};  ///< partners of point i: partners[begin[i] .. begin[i + 1])
    std::vector<int> partners;  ///< each point's in increasing order
    /// Whether every point of y lies within the skin of its origin.
    bool covers(const std::vector<Vec3>& y) const;
  };
  void rebuild_candidates(const std::vector<Vec3>& y);
  /// The hash of y with cell `cell` for the searches the candidate list does not cover;
  /// none when it covers y.
  std::optional<SpatialHash> hash_unless_listed(const std::vector<Vec3>& y, double cell) const;
  /// Calls visit(j, |y_i - y_j|^2) for every partner j of point i that passes the exclusions
  /// with |y_i - y_j| < radius <= R_out: from the hash (of y, cell >= radius) when there is
  /// one, else from the candidate list (which then covers y).
  template <class Visit>
  void for_each_partner_within(const std::vector<Vec3>& y, const std::optional<SpatialHash>& hash,
                               int i, double radius, Visit&& visit) const;
  double candidate_skin_ = 0.0;  ///< [mm], set in the constructor
  CandidateList candidates_;
};

/// Contact area [mm^2]: the current area of the Gauss points with non-zero traction
/// (DESIGN.md §5 "CA"); restrict to `surfaces` when non-empty.
double contact_area(const std::vector<ContactPointTraction>& tractions,
                    const std::vector<int>& surfaces = {});

/// Surfaces for ContactTerm from shell-set names: one surface per name, or all shells as
/// one surface when `names` is empty. Throws ConfigError ("contact.surfaces") for an
/// unknown set.
std::vector<std::vector<int>> contact_surfaces_from_sets(const Mesh& mesh,
                                                         const std::vector<std::string>& names);

}  // namespace valveplan::fem
