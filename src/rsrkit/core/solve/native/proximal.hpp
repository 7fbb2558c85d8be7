// proximal.hpp -- LoopSolver.solve (closure.py's proximal corrector) in C++, held joints
// kept: the closure solve of projection.py's full path.
//
// Step for step the Python solver: each iteration solves the KKT system [[-mu I, J], [J^T,
// M]] (Pinocchio's ConstraintCholeskyDecomposition in Python) for the metric M = diag(RHO
// on free joints, HELD_WEIGHT on held ones), J the Jacobian of the loops' point and frame
// anchor constraints (loops.py's constraint_models, rebuilt here from the same joints and
// placements, Pinocchio's own `jacobian`), adds the coupling rows exactly by a Schur
// complement, and moves q along the step by the backtracking line search of the forward-
// kinematics engine's merit (its residuals are the anchors' position errors: c1Mc2's
// translation, log6). M being diagonal, the KKT solve is its Schur complement: (J M^-1 J^T
// + mu I) a = J M^-1 r_v - r_c, b = M^-1 (r_v - J^T a), the arithmetic Pinocchio's
// factorisation does for a diagonal M (its tree part is then the diagonal itself, its
// Delassus block J M^-1 J^T), without its sparsity bookkeeping (Cassie's projection: 250 k
// instructions a step, 750 k through the factorisation). The step is the minimum-norm one
// in that metric, so idle freedoms and redundant rows need no special case; on a passive
// block with soft directions (Cassie's sigma_r / sigma_1 ~ 1e-7) the proximal term keeps
// it from the long Newton step a truncated pseudo-inverse would take: the configuration
// Python's full path reaches, not another closed one.
#pragma once

#include <vector>

#include "fk_engine.hpp"

#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/constraints.hpp"

namespace rsrkit_native {

class ProximalClosure {
 public:
  // LoopSolver's constants (same names, same values).
  static constexpr double RHO = 1e-3;
  static constexpr double HELD_WEIGHT = 1e9;
  static constexpr double MU = 1e-10;

  using ConstraintModels = std::vector<pinocchio::ConstraintModel>;
  using ConstraintDatas = std::vector<pinocchio::ConstraintData>;

  // The loops of `kin` (its Spec) as anchor constraints on its model; `held_v`: the v
  // columns of the held joints (the metric's heavy entries).
  ProximalClosure(const Engine &kin, const IndexVector &held_v) : kin_(kin), data(kin.model) {
    const Model &model = kin.model;
    for (const Loop &l : kin.spec.loops) {
      if (l.six)
        models_.emplace_back(pinocchio::FrameAnchorConstraintModel(
            model, (pinocchio::JointIndex)l.joint_a, l.placement_a,
            (pinocchio::JointIndex)l.joint_b, l.placement_b));
      else
        models_.emplace_back(pinocchio::PointAnchorConstraintModel(
            model, (pinocchio::JointIndex)l.joint_a, l.placement_a,
            (pinocchio::JointIndex)l.joint_b, l.placement_b));
      datas_.push_back(models_.back().createData());
    }
    nc_ = kin.loop_rows;
    ng_ = (Index)kin.spec.couplings.size();
    const Index nv = model.nv;
    VectorXd metric = VectorXd::Constant(nv, RHO);
    for (Index i : held_v) metric[i] = HELD_WEIGHT;
    m_inv_ = metric.cwiseInverse();
    C_.setZero(ng_, nv);
    Index k = 0;
    for (const Coupling &c : kin.spec.couplings) {
      C_(k, c.follower_v) += 1.0;
      C_(k, c.leader_v) -= c.multiplier;
      ++k;
    }
    Jc_.setZero(nc_, nv);
    W_.resize(nc_, nv);
    delassus_.resize(nc_, nc_);
    forces_v_ = -(m_inv_.asDiagonal() * C_.transpose());  // b of the coupling columns, J = 0
    a0_.resize(nc_);
    b0_.resize(nv);
    af_.resize(nc_, ng_);
    bf_.resize(nv, ng_);
    y_.setZero(nc_);
    r.resize(kin.rows);
    r_try.resize(kin.rows);
    q.resize(model.nq);
    q_try.resize(model.nq);
    dv_alpha.resize(nv);
    J.setZero(kin.rows, nv);
  }

  // Close the loops from q0 with the motors held at `held` (held_values' layout), at most
  // max_iter iterations: the answer in q, its residual in r and its exact constraint
  // Jacobian (Engine::jacobian) in J. data holds the answer's joint Jacobians.
  Judged solve(const VectorXd &q0, const VectorXd &held, const Tolerance &tol, int max_iter) {
    q = q0;
    kin_.set_held(held, q);
    evaluate(q, r);
    double merit = kin_.merit(r);
    y_.setZero();
    int it = 0;
    while (!kin_.closed(r, tol) && it < max_iter) {
      ++it;
      schur_step(r.head(nc_));
      if (ng_) {
        S_.noalias() = C_ * bf_;
        nu_ = -r.tail(ng_);
        nu_.noalias() -= C_ * b0_;
        lu_.compute(S_);
        nu_ = lu_.solve(nu_).eval();
        a0_.noalias() += af_ * nu_;
        b0_.noalias() += bf_ * nu_;
      }
      merit = kin_.line_search(q, b0_, held, merit, dv_alpha, q_try, r_try,
                               [&](const VectorXd &x, VectorXd &res) { evaluate(x, res); });
      q.swap(q_try);
      r.swap(r_try);
      y_ = a0_;
    }
    Judged j;
    kin_.errors(r, j.gap, j.angle);
    j.iterations = it;
    j.converged = j.gap <= tol.length && j.angle <= tol.angle;
    kin_.jacobian(data, J);
    return j;
  }

  Data data;  // the kinematics of the last evaluated q (joint Jacobians, anchors)
  VectorXd q, r, r_try, q_try, dv_alpha;
  MatrixXd J;

 private:
  // The KKT solve of one iteration (file comment) at the anchors' state in data: the step
  // (a0, b0) for the right-hand side (-e - mu y, 0), and (af, bf) for (0, -C^T), the
  // responses to the coupling forces.
  template <typename Residual>
  void schur_step(const Residual &e) {
    const Model &model = kin_.model;
    if (nc_ == 0) {  // couplings only: the metric alone is the KKT matrix
      b0_.setZero();
      bf_ = forces_v_;
      return;
    }
    Index row = 0;
    for (size_t k = 0; k < models_.size(); ++k) {
      const Index n = models_[k].residualSize();
      models_[k].jacobian(model, data, datas_[k], Jc_.middleRows(row, n));
      row += n;
    }
    W_.noalias() = Jc_ * m_inv_.asDiagonal();
    delassus_.noalias() = W_ * Jc_.transpose();
    delassus_.diagonal().array() += MU;
    llt_.compute(delassus_);
    a0_ = e + MU * y_;
    llt_.solveInPlace(a0_);
    b0_.noalias() = -(Jc_.transpose() * a0_);
    b0_.array() *= m_inv_.array();
    if (ng_) {
      af_.noalias() = W_ * (-C_.transpose());
      llt_.solveInPlace(af_);
      bf_ = -C_.transpose();
      bf_.noalias() -= Jc_.transpose() * af_;
      bf_ = m_inv_.asDiagonal() * bf_;
    }
  }

  // LoopSolver._evaluate: residuals at x, the joint Jacobians and anchors left in data.
  void evaluate(const VectorXd &x, VectorXd &res) {
    pinocchio::computeJointJacobians(kin_.model, data, x);
    for (size_t k = 0; k < models_.size(); ++k) models_[k].calc(kin_.model, data, datas_[k]);
    kin_.residuals(data, x, res);
  }

  const Engine &kin_;
  ConstraintModels models_;
  ConstraintDatas datas_;
  Index nc_ = 0, ng_ = 0;
  VectorXd m_inv_, y_, nu_, a0_, b0_;  // m_inv_: the metric's inverse (diagonal)
  MatrixXd C_, Jc_, W_, delassus_, forces_v_, af_, bf_, S_;
  Eigen::LLT<MatrixXd> llt_;
  Eigen::PartialPivLU<MatrixXd> lu_;
};

}  // namespace rsrkit_native
