// fk_engine.hpp -- the happy path of rsrkit's closed-loop forward kinematics, in C++.
//
// Header-only, on the pip wheel's libpinocchio. The Python extension (fk_module.cpp) and
// the standalone benchmark (benchmarks/native/fk_limit.cpp) both run this code. It is a
// line-by-line transcription of rsrkit/core/solve/forward.py (prediction, the reduced
// Newton corrector LoopSolver.solve_reduced, _judge, the continuation along the motor
// path, _polish, _recheck, the conditioning and the closed-loop tangent of
// conditioning.py); docs/solvers.md states the contract. A call that fails returns a
// status; when asked (Request::record_attempts) it also keeps its failed attempts
// (Workspace::attempts), from which Python words the refusal (forward.py's _failure)
// without solving again. Bad input, and the failures of paths the engine does not follow,
// leave the whole call to Python's solver.
//
// Units as in Python: q in Pinocchio's configuration space, v in its tangent space, loop
// gaps in metres, rotations and couplings in radians; tolerances are absolute here (the
// caller scales them by the mechanism's size).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/multibody.hpp"
#include "pinocchio/spatial.hpp"

#include "banded_lu.hpp"
#include "block_triangular.hpp"
#include "predictor.hpp"

namespace rsrkit_native {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using pinocchio::Data;
using pinocchio::Model;
using pinocchio::Motion;
using pinocchio::SE3;
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using IndexVector = std::vector<Index>;

// Constants of forward.py / closure.py / conditioning.py (same names, same values; the
// singularity threshold is the mechanism's, Spec::singular_rcond, and the limit tolerance
// and motor magnitudes come from rsrkit.limits through the Spec).
constexpr double POLISH_RCOND = 1e-2;
constexpr double CLOSURE_FLOOR = 1e-15;
constexpr double JUMP_LIMIT = 0.5;
constexpr double BEND_RATIO = 0.25;  // forward.py's BEND_RATIO and BEND_FLOOR
constexpr double BEND_FLOOR = 0.01;
constexpr double PREDICTION_AGREEMENT = 1e-2;
constexpr double ARMIJO = 1e-4;
constexpr double MIN_STEP = 1e-3;
constexpr double LU_RCOND_FLOOR = 1e-6;
constexpr double STEP_DAMPING = 1e-8;
constexpr double RANK_TOL = 1e-8;  // conditioning.RANK_TOL
constexpr double STILL_POINT = 1e-9;  // closure.STILL_POINT
constexpr double MOTOR_RECHECK = 1e-10;
constexpr int POLISH_ITERATIONS = 3;
constexpr double CONTINUATION_STEP = 0.2;
constexpr int MAX_HALVINGS = 12;
constexpr double PATH_TOLERANCE = 1e-9;

// Requested assembly mode: the start's branch (robots without a classifier), any, or a
// mode of the family's test (1: inside, the designed mode; 2: outside).
enum Requested : int { START_BRANCH = -1, ANY = 0, INSIDE = 1, OUTSIDE = 2 };
// Mode of a configuration: 0 unclassified (no test), 1 inside, 2 outside.

// Why the native path handed the call back to Python (0: it did not).
enum Status : int {
  OK = 0,
  BAD_INPUT = 1,    // motors not finite, off their limits, or a malformed start
  NOT_CONVERGED = 2,
  MODE = 3,
  LIMITS = 4,
  BRANCH = 5,
  SINGULAR = 6,     // near-singular answer (judge or final check)
  RECHECK = 7,      // the answer failed its re-check from scratch (Python reports it)
  NO_PREDICTION = 8 // unused by the engine; reserved for callers
};

struct Loop {
  int joint_a = 0, joint_b = 0;
  SE3 placement_a = SE3::Identity(), placement_b = SE3::Identity();
  bool six = false;  // false: 3d point anchor; true: 6d frame anchor
};

// An independent square sub-block of a square passive block (PassiveStructure.blocks):
// constraint rows and passive columns (positions in passive_v) that no other block's
// rows or columns touch.
struct Block {
  IndexVector rows, cols;
};

struct Coupling {
  Index follower_q = 0, follower_v = 0, leader_q = 0, leader_v = 0;
  double multiplier = 1.0, offset = 0.0;
};

// Everything fixed per mechanism (Python computes it once; see native/__init__.py).
struct Spec {
  std::vector<Loop> loops;
  std::vector<Coupling> couplings;
  IndexVector motor_q;                  // q indices of the motor values (2 per continuous)
  IndexVector motor_v;                  // v index per motor
  std::vector<char> motor_continuous;   // per motor
  VectorXd motor_units;                 // per motor: 1 (rotary) or the scale (prismatic)
  VectorXd motor_lo, motor_hi;          // per motor limits ...
  std::vector<char> motor_limited;      // ... and whether they apply (respect_limits)
  VectorXd motor_bound;                 // per motor: largest |value| (rsrkit.limits.MAX_MAGNITUDE)
  double limit_slack = 1e-10;           // rsrkit.limits.LIMIT_TOLERANCE [rad or sizes]
  IndexVector passive_v;                // increasing
  std::vector<Block> blocks;            // square block-diagonal structure (empty: one block)
  bool square = true;                   // rows == passive == generic rank
  Index rank = 0;                       // generic rank of the passive block
  double scale = 1.0;                   // the mechanism's size [m]
  IndexVector wrap_q, wrap_v;           // full-turn passive revolutes
  VectorXd wrap_lo;                     // their lower limits (the upper ones: the model's)
  double singular_rcond = 1e-6;         // ClosedLoopModel.singular_rcond
  IndexVector limit_q;                  // one-dof joints with a finite range
  VectorXd limit_lo, limit_hi;
  bool respect_limits = true;
  VectorXd velocity_units;              // nv
  bool has_mode_test = false;           // inside iff cos(q[a] + q[b]) >= mode_cos for all
  IndexVector mode_a, mode_b;
  double mode_cos = 1.0;
  bool branch_sign = false;             // no classifier: keep the passive block's orientation
  VectorXd q_home;
  MatrixXd home_tangent;                // nv x motors
  int home_sign = 0;
  // A block that is not square: home's singular directions it is projected on for its
  // orientation (structure.orientation_basis: r x rows and passive x r; empty: none).
  MatrixXd orientation_ut, orientation_v;
  const rsrkit_predictor *predictor = nullptr;  // a family's (predictor.hpp), or none
};

// One call's request (Python fills it from forward_kinematics' arguments).
struct Request {
  const double *motors = nullptr;       // raw motor values, checked here
  const double *start_q = nullptr;      // nullptr: home
  const double *start_tangent = nullptr;  // row-major nv x motors; nullptr: analyse start
  int start_sign = 0;
  const double *last_step = nullptr;    // previous solve's motor step (warm chains)
  const double *last_correction = nullptr;  // nv
  const double *guess = nullptr;        // a family's prediction (replaces the first-order one)
  bool predict = false;  // use spec.predictor, when there is one: for a cold start, and
                         // for a warm one where it agrees with the first-order prediction
                         // (the caller sets it only where the requested mode allows it)
  int requested = START_BRANCH;
  double tol_length = 0.0, tol_angle = 0.0;
  int max_iter = 30;
  bool check_singularity = true;
  bool keep_correction = false;         // a warm start: return last_step / last_correction
  bool answer_tangent = true;           // false: w.tangent of the answer is not wanted (a
                                        // batch that returns none); not computed then
  bool record_attempts = false;         // a refusal keeps its attempts (Workspace::attempts)
};

struct Tolerance {
  double length, angle;
};

// A corrector result (ClosureResult) with its checks (_Judged).
struct Judged {
  double gap = 0.0, angle = 0.0;
  int iterations = 0;
  bool converged = false;
  int mode = 0;
  bool within = true;
  double rcond = 0.0;
  int sign = 0;
  int problem = OK;
  // A BRANCH problem's guard (forward.py's _judge, in its order): 1 the passive block
  // changed orientation, 2 the solve moved `moved` from its prediction (JUMP_LIMIT), 3 it
  // bent more than BEND_RATIO over a motor step of `span`, 4 the motor step `span` from
  // the start is too long to trust (CONTINUATION_STEP).
  int branch = 0;
  double moved = 0.0, span = 0.0;
  double residual() const { return std::max(gap, angle); }
};

// How a failed attempt ended (forward.py's failures): the direct solve, a continuation
// that could not start at its origin, or one that stalled at a fraction `s` of its path.
enum AttemptEnd : int { DIRECT = 0, NO_START = 1, STALLED = 2 };

// One failed attempt of a refused call: its checks, where it ended, how, and from where.
struct Attempt {
  Judged judged;
  VectorXd q;
  int end = DIRECT;
  bool from_home = false;  // a continuation's origin is called "home" (else "the start")
  double s = 0.0;          // STALLED: the fraction of the path accepted
  bool at_target = true;   // false: it ended short of the requested motors
};

// One block's factorisation and buffers.
struct BlockWork {
  MatrixXd A, B, X;
  VectorXd b, x, t;  // t: a vector in band order
  Eigen::PartialPivLU<MatrixXd> lu;
  BandedLU band;  // a block factorised as a band (Engine::banded)
  TriangularLU tri;  // a block factorised block-triangular (Engine::triangular)
  Eigen::JacobiSVD<MatrixXd> svd;  // a piece of a block that is not square
};

// One singular value of a piece (Engine::svd_pieces): its value, piece and index there.
struct PieceValue {
  double s;
  size_t piece;
  Index i;
};

// Per-thread mutable state: Pinocchio's Data and every buffer of a solve.
struct Workspace {
  Data data;
  VectorXd q, q_try, r, r_try, dv, dv_alpha, dvp, held, target, step, predicted;
  VectorXd q_guess, q_best, q_start, col_norm, tmp_v, rb, values, unit_scale;
  VectorXd est_v, est_sign, est_old;  // the band's condition estimate
  MatrixXd least_rows, least_x;      // least_norm's D V and the rows it projects
  Eigen::HouseholderQR<MatrixXd> least_qr;
  Eigen::RowVectorXd least_work;     // the reflectors' workspace (one entry per motor)
  MatrixXd J, Jw, Jp, Jm, T, tangent, best_tangent, start_tangent, X;
  Eigen::PartialPivLU<MatrixXd> lu;
  // The orientation of a block that is not square: Jp V, U^T Jp V and its LU.
  MatrixXd orient_jv, orient_m;
  Eigen::PartialPivLU<MatrixXd> orient_lu;
  // A non-square block's SVD, and the damped step's when it truncates the rank: divide and
  // conquer (as numpy's gesdd, the Python path's), three quarters of JacobiSVD's time.
  Eigen::BDCSVD<MatrixXd> svd;
  // The damped step of a block with every singular value kept (damped()): A^T A's largest
  // eigenvalue and the QR of A stacked on sqrt(lambda) I.
  MatrixXd gram, stacked;
  VectorXd stacked_rhs;
  Eigen::SelfAdjointEigenSolver<MatrixXd> gram_eigen;
  Eigen::HouseholderQR<MatrixXd> stacked_qr;
  std::vector<BlockWork> blocks;  // per Spec::blocks
  std::vector<BlockWork> pieces;  // per Engine::svd_pieces
  std::vector<PieceValue> values_desc;  // the pieces' singular values, largest first
  // Continuation: the last accepted point of the path and the step being tried.
  VectorXd path_q, path_guess, path_held0, path_goal, path_values, path_span;
  MatrixXd path_tangent;
  // The configuration whose forward kinematics `data` holds and whose residual is r, both
  // computed from scratch by the last correct() (valid: `evaluated`), for recheck().
  VectorXd q_evaluated;
  bool evaluated = false;
  // Outputs of the last successful solve (w.q, w.tangent hold the answer).
  VectorXd out_step, out_correction;
  Judged out;
  // A refused call's failed attempts (Request::record_attempts), in the order made, and
  // the continuations it started (forward.py's origins): valid when solve() returned a
  // problem status and `attempts` is not empty.
  std::vector<Attempt> attempts;
  int origins = 0;

  explicit Workspace(const Model &model) : data(model) {}
};

class Engine {
 public:
  Model model;
  Spec spec;
  Index nq, nv, nm, np, rows, loop_rows;
  VectorXd row_weight;            // 1/scale on loop position rows, 1 elsewhere
  std::vector<char> position_row;  // per loop row
  std::vector<std::vector<char>> support;  // per joint: which v columns move it
  std::vector<IndexVector> loop_cols;  // per loop: the v columns its rows depend on
  std::vector<IndexVector> col_rows;   // per v column: the rows that depend on it
  // The square passive block's pieces: Spec::blocks, or the whole block as one piece
  // when it is factorised from its pattern; each with its band ordering (plans, whose
  // entries also give its column sums), its block lower-triangular form (tplans), and how
  // it is factorised: in that form (triangular), as a band (banded), else by a dense LU.
  std::vector<Block> blocks;
  std::vector<BandPlan> plans;
  std::vector<TriangularPlan> tplans;
  std::vector<char> banded, triangular;
  bool pattern_path = false;      // some piece is a band or triangular: filled from the pattern
  // A passive block that is not square, split into its independent pieces (rows, passive
  // positions; the columns no row touches and the rows that touch no passive column left
  // out): its SVD is the union of theirs. Empty: one SVD of the whole block.
  std::vector<Block> svd_pieces;
  int block_parity = 1;           // sign of the row and column permutations to blocks
  std::mutex mutex;               // guards `shared` (the single-call workspace)
  Workspace shared;

  Engine(const Model &model_, Spec spec_)
      : model(model_), spec(std::move(spec_)), shared(model) {
    nq = model.nq;
    nv = model.nv;
    nm = (Index)spec.motor_v.size();
    np = (Index)spec.passive_v.size();
    loop_rows = 0;
    for (const auto &l : spec.loops) {
      if (l.joint_a < 0 || l.joint_a >= model.njoints || l.joint_b < 0 ||
          l.joint_b >= model.njoints)
        throw std::invalid_argument("a loop names a joint id outside the model");
      for (int k = 0; k < (l.six ? 6 : 3); ++k) position_row.push_back(!l.six || k < 3);
      loop_rows += l.six ? 6 : 3;
    }
    rows = loop_rows + (Index)spec.couplings.size();
    row_weight = VectorXd::Ones(rows);
    const double inv = 1.0 / spec.scale;
    for (Index i = 0; i < loop_rows; ++i)
      if (position_row[i]) row_weight[i] = inv;
    check_indices();
    block_parity = check_blocks();
    support.assign(model.njoints, std::vector<char>(nv, 0));
    for (int j = 1; j < model.njoints; ++j)
      for (Index c = 0; c < nv; ++c) support[j][c] = model.sparsity_pattern_vector[j][c];
    plan_pattern();
    prepare(shared);
  }

  void prepare(Workspace &w) const {
    w.q.resize(nq);
    w.q_try.resize(nq);
    w.q_guess.resize(nq);
    w.q_best.resize(nq);
    w.q_start.resize(nq);
    w.r.resize(rows);
    w.r_try.resize(rows);
    w.dv.setZero(nv);
    w.dv_alpha.setZero(nv);
    w.tmp_v.setZero(nv);
    w.rb.resize(rows);
    w.values.resize(nm);
    w.dvp.resize(np);
    w.held.resize((Index)spec.motor_q.size());
    w.target.resize(nm);
    w.step.resize(nm);
    w.predicted.resize(nv);
    w.J.setZero(rows, nv);
    w.Jw.setZero(rows, nv);
    w.Jp.resize(rows, np);
    w.Jm.resize(rows, nm);
    w.T.resize(np, nm);
    w.tangent.setZero(nv, nm);
    w.best_tangent.setZero(nv, nm);
    w.start_tangent.setZero(nv, nm);
    w.col_norm.resize(np);
    w.out_step.resize(nm);
    w.out_correction.resize(nv);
    w.path_q.resize(nq);
    w.path_guess.resize(nq);
    w.path_held0.resize(nm);
    w.path_goal.resize(nm);
    w.path_values.resize(nm);
    w.path_span.resize(nm);
    w.orient_jv.resize(rows, spec.orientation_v.cols());
    w.orient_m.resize(spec.orientation_v.cols(), spec.orientation_v.cols());
    w.orient_lu = Eigen::PartialPivLU<MatrixXd>(spec.orientation_v.cols());
    w.path_tangent.setZero(nv, nm);
    w.unit_scale.setOnes(np);
    w.pieces.resize(svd_pieces.size());
    for (size_t k = 0; k < svd_pieces.size(); ++k)
      w.pieces[k].A.setZero((Index)svd_pieces[k].rows.size(), (Index)svd_pieces[k].cols.size());
    w.values_desc.reserve((size_t)np);
    w.blocks.resize(blocks.size());
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Index n = (Index)blocks[k].rows.size();
      BlockWork &b = w.blocks[k];
      b.A.setZero(n, n);
      b.B.resize(n, nm);
      b.X.resize(n, nm);
      b.b.resize(n);
      b.x.resize(n);
      b.t.resize(n);
      b.lu = Eigen::PartialPivLU<MatrixXd>(n);
      if (pattern_path && banded[k]) b.band.resize(n, plans[k].kl, plans[k].ku);
      if (pattern_path && triangular[k]) b.tri.resize(tplans[k]);
    }
  }

  // -- residuals and Jacobians (LoopSolver._loop_errors, getConstraintsJacobian) ----------
  static SE3 anchor(const Data &data, int joint, const SE3 &placement) {
    return joint > 0 ? SE3(data.oMi[joint] * placement) : placement;
  }

  // Residuals at `qc`, whose forward kinematics is in `data` (loops, then couplings).
  void residuals(const Data &data, const VectorXd &qc, VectorXd &out) const {
    Index row = 0;
    for (const auto &l : spec.loops) {
      const SE3 oMc1 = anchor(data, l.joint_a, l.placement_a);
      const SE3 oMc2 = anchor(data, l.joint_b, l.placement_b);
      const SE3 c1Mc2 = oMc1.actInv(oMc2);
      if (!l.six) {
        out.segment<3>(row) = c1Mc2.translation();
        row += 3;
      } else {
        out.segment<6>(row) = pinocchio::log6(c1Mc2).toVector();
        row += 6;
      }
    }
    for (const auto &c : spec.couplings)
      out[row++] = qc[c.follower_q] - c.multiplier * qc[c.leader_q] - c.offset;
  }

  // (largest loop gap [m], largest 6d rotation or coupling error [rad]) of a residual.
  void errors(const VectorXd &res, double &gap, double &angle) const {
    gap = angle = 0.0;
    for (Index row = 0; row < loop_rows; row += 3) {
      const double n = std::sqrt(res[row] * res[row] + res[row + 1] * res[row + 1] +
                                 res[row + 2] * res[row + 2]);
      if (position_row[row])
        gap = std::max(gap, n);
      else
        angle = std::max(angle, n);
    }
    for (Index row = loop_rows; row < rows; ++row) angle = std::max(angle, std::abs(res[row]));
  }

  bool closed(const VectorXd &res, const Tolerance &tol) const {
    double gap, angle;
    errors(res, gap, angle);
    return gap <= tol.length && angle <= tol.angle;
  }

  // Squared residual with position rows in units of the mechanism's size (_merit).
  double merit(const VectorXd &res) const {
    double m = 0.0;
    for (Index i = 0; i < loop_rows; ++i) {
      const double s = position_row[i] ? res[i] / spec.scale : res[i];
      m += s * s;
    }
    double c = 0.0;
    for (Index i = loop_rows; i < rows; ++i) c += res[i] * res[i];
    return m + c;
  }

  // d(residual)/dv from the joint Jacobians in `data` (after computeJointJacobians).
  // Only the entries of the structural pattern are written (the rest stays the zero that
  // prepare() set): a joint that moves both anchors moves the loop rigidly.
  // `closing`: the Newton step's Jacobian (LoopSolver._current_step_jacobian): in a point
  // loop's rows, a joint that moves neither anchor point (a pin through the anchor: the
  // loop never sees it) has a zero column instead of the exact derivative's turn of the
  // open gap, R1^T (w x (p2 - p1)), so the minimum-norm step leaves it where it is.
  void jacobian(const Data &data, MatrixXd &J, bool closing = false) const {
    Index row = 0;
    for (size_t li = 0; li < spec.loops.size(); ++li) {
      const Loop &l = spec.loops[li];
      const SE3 oMc1 = anchor(data, l.joint_a, l.placement_a);
      const SE3 oMc2 = anchor(data, l.joint_b, l.placement_b);
      const std::vector<char> &s1 = support[l.joint_a];
      const std::vector<char> &s2 = support[l.joint_b];
      if (!l.six) {
        // d/dv of R1^T (p2 - p1): -R1^T (v + w x p2) for a joint moving anchor 1 alone,
        // +R1^T (v + w x p2) for one moving anchor 2 alone ((v, w): its world twist).
        const Eigen::Matrix3d R1t = oMc1.rotation().transpose();
        const Eigen::Vector3d p1 = oMc1.translation(), p2 = oMc2.translation();
        for (Index jj : loop_cols[li]) {
          const auto Jcol = data.J.col(jj);
          if (closing && s1[jj] &&
              (Jcol.head<3>() + Jcol.tail<3>().cross(p1)).norm() <= STILL_POINT * spec.scale) {
            J.col(jj).segment<3>(row).setZero();  // it moves neither point
            continue;
          }
          const Eigen::Vector3d point = Jcol.head<3>() + Jcol.tail<3>().cross(p2);
          if (s1[jj])
            J.col(jj).segment<3>(row).noalias() = -(R1t * point);
          else
            J.col(jj).segment<3>(row).noalias() = R1t * point;
        }
        row += 3;
      } else {
        // The exact derivative of log6(c1Mc2) (LoopSolver._current_loop_jacobian):
        // Jlog6(c1Mc2) times the relative velocity of the two frames in frame c2.
        const SE3 c1Mc2 = oMc1.actInv(oMc2);
        Eigen::Matrix<double, 6, 6> Jlog;
        pinocchio::Jlog6(c1Mc2, Jlog);
        const Eigen::Matrix<double, 6, 6> M = Jlog * oMc2.inverse().toActionMatrix();
        for (Index jj : loop_cols[li]) {
          auto col = J.col(jj).segment<6>(row);
          if (s1[jj])
            col.noalias() = -(M * data.J.col(jj));
          else
            col.noalias() = M * data.J.col(jj);
        }
        row += 6;
      }
    }
    for (const auto &c : spec.couplings) {
      J(row, c.follower_v) = 0.0;
      J(row, c.leader_v) = 0.0;
      J(row, c.follower_v) += 1.0;
      J(row, c.leader_v) -= c.multiplier;
      ++row;
    }
  }

  // -- the passive block's solve (conditioning.py: _lu_solve, _damped) --------------------
  void damped(Workspace &w, const MatrixXd &A, const VectorXd &b, Index rank,
              VectorXd &x) const {
    x.setZero(A.cols());
    if (A.size() == 0) return;
    if (rank >= A.cols() && A.rows() >= A.cols()) {
      tikhonov(w, A, b, x);
      return;
    }
    w.svd.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VectorXd &s = w.svd.singularValues();
    const Index k = std::min<Index>(rank, s.size());
    if (k == 0 || !(s[0] > 0.0)) return;
    const double lambda = (STEP_DAMPING * s[0]) * (STEP_DAMPING * s[0]);
    VectorXd coef = w.svd.matrixU().leftCols(k).transpose() * b;
    for (Index i = 0; i < k; ++i) coef[i] *= s[i] / (s[i] * s[i] + lambda);
    x.noalias() = w.svd.matrixV().leftCols(k) * coef;
  }

  // damped() keeping every singular value (A: rows >= cols): sum_i v_i s_i / (s_i^2 +
  // lambda) u_i^T b is the minimiser of |A x - b|^2 + lambda |x|^2, the least-squares
  // solution of [A; sqrt(lambda) I] x = [b; 0], which a Householder QR gives without an
  // SVD; s_1^2 is the largest eigenvalue of A^T A (exact to rounding, the top of the
  // spectrum being well conditioned). On the double layer's 21 x 21 block 18 against
  // 88 us. Both ways the directions of singular values near sqrt(lambda) carry rounding
  // errors of order eps s_1 / sqrt(lambda), 1e-8 relative: the same as between two SVDs
  // (Eigen's and LAPACK's, the Python path's), whose vectors of clustered small singular
  // values are determined to eps s_1 / gap.
  void tikhonov(Workspace &w, const MatrixXd &A, const VectorXd &b, VectorXd &x) const {
    const Index m = A.rows(), n = A.cols();
    w.gram.noalias() = A.transpose() * A;
    w.gram_eigen.compute(w.gram, Eigen::EigenvaluesOnly);
    const double top = w.gram_eigen.eigenvalues()[n - 1];  // ascending
    if (!(top > 0.0) || w.gram_eigen.info() != Eigen::Success) return;  // A = 0 (or NaN)
    w.stacked.resize(m + n, n);
    w.stacked.topRows(m) = A;
    w.stacked.bottomRows(n).setZero();
    w.stacked.bottomRows(n).diagonal().setConstant(STEP_DAMPING * std::sqrt(top));
    w.stacked_rhs.resize(m + n);
    w.stacked_rhs.head(m) = b;
    w.stacked_rhs.tail(n).setZero();
    w.stacked_qr.compute(w.stacked);
    x.noalias() = w.stacked_qr.solve(w.stacked_rhs);
  }

  // The blocks of A (rows x passive) factorised; the reciprocal condition of the whole
  // (conditioning.py: _block_rcond): in the 1-norm a block-diagonal matrix has
  // |A| = max_k |A_k| and |A^-1| = max_k |A_k^-1|, so rcond = min_k(rcond_k |A_k|) / max_k |A_k|.
  double factor_blocks(Workspace &w, const MatrixXd &A) const {
    double low = std::numeric_limits<double>::infinity(), high = 0.0;
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Block &s = blocks[k];
      BlockWork &b = w.blocks[k];
      const Index n = (Index)s.rows.size();
      for (Index j = 0; j < n; ++j)
        for (Index i = 0; i < n; ++i) b.A(i, j) = A(s.rows[(size_t)i], s.cols[(size_t)j]);
      const double norm = l1_norm(b.A);
      b.lu.compute(b.A);
      low = std::min(low, dense_rcond(b.lu, norm) * norm);
      high = std::max(high, norm);
    }
    return high > 0.0 && low > 0.0 ? low / high : 0.0;
  }

  // x = A^-1 b by the factorised blocks (x: passive positions).
  void solve_blocks(Workspace &w, const VectorXd &b, VectorXd &x) const {
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Block &s = blocks[k];
      BlockWork &bw = w.blocks[k];
      for (size_t i = 0; i < s.rows.size(); ++i) bw.b[(Index)i] = b[s.rows[i]];
      bw.x.noalias() = bw.lu.solve(bw.b);
      for (size_t j = 0; j < s.cols.size(); ++j) x[s.cols[j]] = bw.x[(Index)j];
    }
  }

  void step_solve(Workspace &w, const MatrixXd &A, const VectorXd &b, VectorXd &x) const {
    if (spec.square && !blocks.empty()) {
      if (factor_blocks(w, A) > LU_RCOND_FLOOR) {
        x.resize(A.cols());
        solve_blocks(w, b, x);
        return;
      }
      damped(w, A, b, A.cols(), x);
      return;
    }
    if (spec.square) {
      w.lu.compute(A);
      if (dense_rcond(w.lu, l1_norm(A)) > LU_RCOND_FLOOR) {
        x.noalias() = w.lu.solve(b);
        return;
      }
      damped(w, A, b, A.cols(), x);
      return;
    }
    damped(w, A, b, spec.rank, x);
  }

  // -- the passive block from its structural pattern (large blocks: banded_lu.hpp) --------
  // Entry (row i, passive k) of the weighted passive block over `scale`, for the pieces:
  // J(i, passive_v[k]) row_weight[i] / scale[k], read only where the pattern allows it.
  // Factorises every piece; returns the reciprocal condition of the whole in the 1-norm
  // (as factor_blocks: min_k(rcond_k |A_k|) / max_k |A_k|, each rcond_k the dense LU's
  // estimate, for a band the same estimator over the band's solves).
  double factor_pattern(Workspace &w, const VectorXd &scale) const {
    double low = std::numeric_limits<double>::infinity(), high = 0.0;
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Block &s = blocks[k];
      const BandPlan &p = plans[k];
      BlockWork &b = w.blocks[k];
      const bool band = banded[k];
      double norm = 0.0, rc;
      if (triangular[k]) {  // J is exactly zero off the pattern: read the blocks from it
        norm = b.tri.factor(tplans[k], [&](Index i, Index j) {
          const Index row = s.rows[(size_t)i], kp = s.cols[(size_t)j];
          return w.J(row, spec.passive_v[kp]) * row_weight[row] / scale[kp];
        });
        rc = b.tri.rcond(tplans[k], norm, w.est_v, w.est_sign, w.est_old);
      } else {
        if (band)
          b.band.clear();
        else
          b.A.setZero();
        for (Index c = 0; c < p.n; ++c) {
          const Index local = p.col_order[(size_t)c], kp = s.cols[(size_t)local];
          const Index v = spec.passive_v[kp];
          const double d = scale[kp];
          double sum = 0.0;
          for (const auto &e : p.entries[(size_t)c]) {
            const Index row = s.rows[(size_t)e.second];
            const double x = w.J(row, v) * row_weight[row] / d;
            sum += std::abs(x);
            if (band)
              b.band.at(e.first, c) = x;
            else
              b.A(e.second, local) = x;
          }
          norm = std::max(norm, sum);
        }
        if (band) {
          b.band.factor();
          rc = band_rcond(w, k, norm);
        } else {
          b.lu.compute(b.A);
          rc = dense_rcond(b.lu, norm);
        }
      }
      const double value = rc * norm;
      low = std::min(low, value >= 0.0 ? value : 0.0);
      high = std::max(high, norm);
    }
    return high > 0.0 && low > 0.0 ? low / high : 0.0;
  }

  // PartialPivLU::rcond of piece k from its band (Eigen's rcond_estimate_helper), the
  // estimator run in the piece's own row and column order.
  double band_rcond(Workspace &w, size_t k, double norm) const {
    const BandPlan &p = plans[k];
    BlockWork &b = w.blocks[k];
    if (p.n == 0) return std::numeric_limits<double>::infinity();
    if (norm == 0.0 || !b.band.regular()) return 0.0;
    if (p.n == 1) return 1.0;
    auto solve = [&](VectorXd &v) {  // local rows -> local columns
      for (Index i = 0; i < p.n; ++i) b.t[i] = v[p.row_order[(size_t)i]];
      b.band.solve(b.t);
      for (Index c = 0; c < p.n; ++c) v[p.col_order[(size_t)c]] = b.t[c];
    };
    auto solve_t = [&](VectorXd &v) {  // local columns -> local rows
      for (Index c = 0; c < p.n; ++c) b.t[c] = v[p.col_order[(size_t)c]];
      b.band.solve_transpose(b.t);
      for (Index i = 0; i < p.n; ++i) v[p.row_order[(size_t)i]] = b.t[i];
    };
    const double inverse = inverse_norm1_estimate(p.n, solve, solve_t, w.est_v, w.est_sign,
                                                  w.est_old);
    const double estimate = inverse == 0.0 ? 0.0 : (1.0 / inverse) / norm;
    return lu_rcond(estimate, p.n, [&](Index j) { return b.band.at(j, j); }, norm);
  }

  // x = A^-1 b by the factorised pieces (b: weighted rows, x: passive positions).
  void solve_pattern(Workspace &w, const VectorXd &rhs, VectorXd &x) const {
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Block &s = blocks[k];
      BlockWork &b = w.blocks[k];
      if (triangular[k]) {
        for (size_t i = 0; i < s.rows.size(); ++i) b.t[(Index)i] = rhs[s.rows[i]];
        b.tri.solve(tplans[k], b.t);
        for (size_t j = 0; j < s.cols.size(); ++j) x[s.cols[j]] = b.t[(Index)j];
        continue;
      }
      if (!banded[k]) {
        for (size_t i = 0; i < s.rows.size(); ++i) b.b[(Index)i] = rhs[s.rows[i]];
        b.x.noalias() = b.lu.solve(b.b);
        for (size_t j = 0; j < s.cols.size(); ++j) x[s.cols[j]] = b.x[(Index)j];
        continue;
      }
      const BandPlan &p = plans[k];
      for (Index i = 0; i < p.n; ++i) b.t[i] = rhs[s.rows[(size_t)p.row_order[(size_t)i]]];
      b.band.solve(b.t);
      for (Index c = 0; c < p.n; ++c) x[s.cols[(size_t)p.col_order[(size_t)c]]] = b.t[c];
    }
  }

  // step_solve from the pattern: the pieces' LU, else (near a singularity) the damped
  // step of the dense weighted block.
  void step_solve_pattern(Workspace &w, const VectorXd &rhs, VectorXd &x) const {
    x.resize(np);
    if (factor_pattern(w, w.unit_scale) > LU_RCOND_FLOOR) {
      solve_pattern(w, rhs, x);
      return;
    }
    for (Index k = 0; k < np; ++k)
      w.Jp.col(k) = w.J.col(spec.passive_v[k]).cwiseProduct(row_weight);
    damped(w, w.Jp, rhs, np, x);
  }

  // analyse() from the pattern: unit columns, the pieces' LU, their orientation, the tangent.
  // conditioning.py's _unit_columns: each passive column's scale is its norm, but a
  // column below RANK_TOL of the largest is round-off of a zero column (a free base moves
  // both anchors of every loop; a rod spinning about its own axis moves neither), left
  // unscaled: scaled to unit norm it would add a spurious direction (a 1e9 tangent).
  static void unit_scale(VectorXd &norms) {
    const double top = norms.size() ? norms.maxCoeff() : 0.0;
    for (Index k = 0; k < norms.size(); ++k)
      if (!(top > 0.0 && norms[k] > RANK_TOL * top)) norms[k] = 1.0;
  }

  // The weighted passive columns' norms, through the Jacobian's structural pattern, as
  // scales (unit_scale).
  void pattern_column_norms(Workspace &w) const {
    for (Index k = 0; k < np; ++k) {
      const Index v = spec.passive_v[k];
      double sum = 0.0;
      for (Index row : col_rows[v]) {
        const double x = w.J(row, v) * row_weight[row];
        sum += x * x;
      }
      w.col_norm[k] = std::sqrt(sum);
    }
    unit_scale(w.col_norm);
  }

  void analyse_pattern(Workspace &w, MatrixXd &tangent, double &rcond, int &sign,
                       bool with_tangent) const {
    for (Index k = 0; k < nm; ++k)
      w.Jm.col(k) = w.J.col(spec.motor_v[k]).cwiseProduct(row_weight);
    pattern_column_norms(w);
    rcond = factor_pattern(w, w.col_norm);
    if (spec.branch_sign) sign = blocks_sign(w);
    if (!(rcond > 0.0)) {
      rcond = 0.0;
      return;
    }
    if (with_tangent) blocks_tangent(w, tangent);
  }

  // The orientation of the factorised square blocks (the passive block's sign): their
  // determinants' signs and the permutations' parity.
  int blocks_sign(const Workspace &w) const {
    int s = block_parity;
    for (size_t k = 0; k < blocks.size(); ++k) {
      const BlockWork &b = w.blocks[k];
      if (pattern_path && triangular[k]) {
        s *= b.tri.determinant_sign(tplans[k]);
      } else if (pattern_path && banded[k]) {
        s *= plans[k].parity * b.band.determinant_sign();
      } else {
        s *= sign_of(b.lu.determinant());
      }
    }
    return s;
  }

  // dq_passive/d(motors) = -Jp^-1 Jm block by block on the factorised square blocks (a
  // band's solve column by column), in the joints' own units (divided by the column
  // scales).
  void blocks_tangent(Workspace &w, MatrixXd &tangent) const {
    for (size_t k = 0; k < blocks.size(); ++k) {
      const Block &s = blocks[k];
      BlockWork &b = w.blocks[k];
      if (pattern_path && triangular[k]) {
        for (Index m = 0; m < nm; ++m) {
          for (size_t i = 0; i < s.rows.size(); ++i) b.t[(Index)i] = w.Jm(s.rows[i], m);
          b.tri.solve(tplans[k], b.t);
          for (size_t j = 0; j < s.cols.size(); ++j) {
            const Index c = s.cols[j];
            tangent(spec.passive_v[c], m) = -b.t[(Index)j] / w.col_norm[c];
          }
        }
        continue;
      }
      if (!(pattern_path && banded[k])) {
        for (size_t i = 0; i < s.rows.size(); ++i) b.B.row((Index)i) = w.Jm.row(s.rows[i]);
        b.X.noalias() = b.lu.solve(b.B);
        for (size_t j = 0; j < s.cols.size(); ++j) {
          const Index c = s.cols[j];
          tangent.row(spec.passive_v[c]) = -b.X.row((Index)j) / w.col_norm[c];
        }
        continue;
      }
      const BandPlan &p = plans[k];
      for (Index m = 0; m < nm; ++m) {
        for (Index i = 0; i < p.n; ++i) b.t[i] = w.Jm(s.rows[(size_t)p.row_order[(size_t)i]], m);
        b.band.solve(b.t);
        for (Index c = 0; c < p.n; ++c) {
          const Index kp = s.cols[(size_t)p.col_order[(size_t)c]];
          tangent(spec.passive_v[kp], m) = -b.t[c] / w.col_norm[kp];
        }
      }
    }
  }

  // The structural pattern (loop_cols, col_rows) and how the square passive block is
  // factorised: its pieces (Spec::blocks, or the whole), each in block lower-triangular
  // form when its pattern splits (block_triangular.hpp: the double layer's 21 x 21 as
  // 9, 1, 1, 1, 9), else as a band from two rows up. RSRKIT_NATIVE_BAND=always forces the
  // band, =never the dense LU (tests compare the three).
  void plan_pattern() {
    loop_cols.assign(spec.loops.size(), {});
    col_rows.assign((size_t)nv, {});
    std::vector<IndexVector> row_cols((size_t)rows);
    Index row = 0;
    for (size_t li = 0; li < spec.loops.size(); ++li) {
      const Loop &l = spec.loops[li];
      const Index dim = l.six ? 6 : 3;
      for (Index c = 0; c < nv; ++c)
        if (support[l.joint_a][c] != support[l.joint_b][c]) loop_cols[li].push_back(c);
      for (Index i = row; i < row + dim; ++i) row_cols[(size_t)i] = loop_cols[li];
      row += dim;
    }
    for (const auto &c : spec.couplings) {
      row_cols[(size_t)row] = {c.follower_v};
      if (c.leader_v != c.follower_v) row_cols[(size_t)row].push_back(c.leader_v);
      ++row;
    }
    for (Index i = 0; i < rows; ++i)
      for (Index c : row_cols[(size_t)i]) col_rows[(size_t)c].push_back(i);
    blocks = spec.blocks;
    const char *env = std::getenv("RSRKIT_NATIVE_BAND");
    const std::string choice = env ? env : "";
    if (choice == "never" || np == 0) return;
    IndexVector passive_pos((size_t)nv, -1);
    for (Index k = 0; k < np; ++k) passive_pos[(size_t)spec.passive_v[k]] = k;
    if (!spec.square) {
      plan_svd_pieces(row_cols, passive_pos);
      return;
    }
    const bool whole = blocks.empty();
    if (whole) {
      Block b;
      for (Index i = 0; i < rows; ++i) b.rows.push_back(i);
      for (Index k = 0; k < np; ++k) b.cols.push_back(k);
      blocks.push_back(b);
    }
    bool any = false;
    for (const Block &b : blocks) {
      IndexVector local((size_t)np, -1);
      for (size_t j = 0; j < b.cols.size(); ++j) local[(size_t)b.cols[j]] = (Index)j;
      std::vector<IndexVector> pattern(b.rows.size());
      bool inside = true;  // the piece's rows touch only its own columns
      for (size_t i = 0; i < b.rows.size(); ++i)
        for (Index c : row_cols[(size_t)b.rows[i]]) {
          const Index kp = passive_pos[(size_t)c];
          if (kp < 0) continue;  // a motor column
          if (local[(size_t)kp] < 0) inside = false;
          else pattern[i].push_back(local[(size_t)kp]);
        }
      if (!inside) {  // the blocks do not match the pattern: keep the dense path
        blocks = spec.blocks;
        plans.clear();
        tplans.clear();
        banded.clear();
        triangular.clear();
        return;
      }
      plans.push_back(band_order(pattern));
      tplans.push_back(triangular_order(pattern));
      const bool tri = choice != "always" && !tplans.back().blocks.empty();
      const bool band = !tri && (choice == "always" || cheaper_as_band(plans.back()));
      triangular.push_back(tri);
      banded.push_back(band);
      any = any || band || tri;
    }
    if (!any) {  // every piece dense: the plain path (no pattern fill)
      blocks = spec.blocks;
      plans.clear();
      tplans.clear();
      banded.clear();
      triangular.clear();
      return;
    }
    pattern_path = true;
    if (whole) block_parity = 1;
  }

  // The connected pieces of a passive block that is not square (union-find over rows and
  // passive columns sharing a pattern entry); kept when they are smaller than the whole.
  void plan_svd_pieces(const std::vector<IndexVector> &row_cols, const IndexVector &passive_pos) {
    std::vector<Index> parent((size_t)(rows + np));
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = (Index)i;
    auto root = [&](Index i) {
      while (parent[(size_t)i] != i) i = parent[(size_t)i] = parent[(size_t)parent[(size_t)i]];
      return i;
    };
    for (Index i = 0; i < rows; ++i)
      for (Index c : row_cols[(size_t)i]) {
        const Index kp = passive_pos[(size_t)c];
        if (kp < 0) continue;
        const Index a = root(i), b = root(rows + kp);
        if (a != b) parent[(size_t)std::max(a, b)] = std::min(a, b);
      }
    std::vector<Block> found;
    std::vector<Index> slot((size_t)(rows + np), -1);
    for (Index n = 0; n < rows + np; ++n) {
      const Index r = root(n);
      if (slot[(size_t)r] < 0) {
        slot[(size_t)r] = (Index)found.size();
        found.emplace_back();
      }
      Block &b = found[(size_t)slot[(size_t)r]];
      (n < rows ? b.rows : b.cols).push_back(n < rows ? n : n - rows);
    }
    Index covered_rows = 0, covered_cols = 0;
    for (const Block &b : found)
      if (!b.rows.empty() && !b.cols.empty()) {
        svd_pieces.push_back(b);
        covered_rows += (Index)b.rows.size();
        covered_cols += (Index)b.cols.size();
      }
    if (svd_pieces.size() == 1 && covered_rows == rows && covered_cols == np) svd_pieces.clear();
  }

  // The SVD of every piece of the weighted passive block over `scale` (as factor_pattern
  // reads it), and all their singular values, largest first.
  void decompose_pieces(Workspace &w, const VectorXd &scale) const {
    w.values_desc.clear();
    for (size_t k = 0; k < svd_pieces.size(); ++k) {
      const Block &p = svd_pieces[k];
      BlockWork &b = w.pieces[k];
      for (size_t j = 0; j < p.cols.size(); ++j) {
        const Index kp = p.cols[j], v = spec.passive_v[kp];
        for (size_t i = 0; i < p.rows.size(); ++i) {
          const Index row = p.rows[i];
          b.A((Index)i, (Index)j) = w.J(row, v) * row_weight[row] / scale[kp];
        }
      }
      b.svd.compute(b.A, Eigen::ComputeThinU | Eigen::ComputeThinV);
      const VectorXd &sv = b.svd.singularValues();
      for (Index i = 0; i < sv.size(); ++i) w.values_desc.push_back({sv[i], k, i});
    }
    std::stable_sort(w.values_desc.begin(), w.values_desc.end(),
                     [](const PieceValue &a, const PieceValue &b) { return a.s > b.s; });
  }

  // damped() of the whole block from its pieces: the `rank` largest singular values of
  // the whole are the largest of the union of the pieces'.
  void damped_pieces(Workspace &w, const VectorXd &rhs, Index rank, VectorXd &x) const {
    x.setZero(np);
    decompose_pieces(w, w.unit_scale);
    const Index k = std::min<Index>(rank, (Index)w.values_desc.size());
    if (k == 0 || !(w.values_desc[0].s > 0.0)) return;
    const double s0 = w.values_desc[0].s;
    const double lambda = (STEP_DAMPING * s0) * (STEP_DAMPING * s0);
    for (Index t = 0; t < k; ++t) {
      const PieceValue &e = w.values_desc[(size_t)t];
      const Block &p = svd_pieces[e.piece];
      const BlockWork &b = w.pieces[e.piece];
      const auto u = b.svd.matrixU().col(e.i);
      double coef = 0.0;
      for (size_t i = 0; i < p.rows.size(); ++i) coef += u[(Index)i] * rhs[p.rows[i]];
      coef *= e.s / (e.s * e.s + lambda);
      const auto v = b.svd.matrixV().col(e.i);
      for (size_t j = 0; j < p.cols.size(); ++j) x[p.cols[j]] += coef * v[(Index)j];
    }
  }

  // analyse() of a block that is not square from its pieces: sigma_r / sigma_1 of the
  // whole and the minimum-norm tangent at the generic rank r.
  // structure.passive_sign of a block that is not square: the sign of det(U^T Jp V), Jp
  // the row-weighted passive columns of w.J; 0 without a basis (rank 0).
  int orientation_sign(Workspace &w) const {
    const Index r = spec.orientation_v.cols();
    if (r == 0) return 0;
    w.orient_jv.setZero();
    for (Index k = 0; k < np; ++k)
      w.orient_jv.noalias() +=
          w.J.col(spec.passive_v[k]).cwiseProduct(row_weight) * spec.orientation_v.row(k);
    w.orient_m.noalias() = spec.orientation_ut * w.orient_jv;
    w.orient_lu.compute(w.orient_m);
    return sign_of(w.orient_lu.determinant());
  }

  void analyse_pieces(Workspace &w, MatrixXd &tangent, double &rcond) const {
    for (Index k = 0; k < nm; ++k)
      w.Jm.col(k) = w.J.col(spec.motor_v[k]).cwiseProduct(row_weight);
    pattern_column_norms(w);
    decompose_pieces(w, w.col_norm);
    const Index k = spec.rank;
    if (k == 0 || w.values_desc.empty() || !(w.values_desc[0].s > 0.0)) {
      rcond = k == 0 ? 1.0 : 0.0;
      return;
    }
    const double sk = k <= (Index)w.values_desc.size() ? w.values_desc[(size_t)(k - 1)].s : 0.0;
    rcond = sk / w.values_desc[0].s;
    if (!(rcond > 0.0)) return;
    for (Index t = 0; t < k; ++t) {
      const PieceValue &e = w.values_desc[(size_t)t];
      const Block &p = svd_pieces[e.piece];
      const BlockWork &b = w.pieces[e.piece];
      const auto u = b.svd.matrixU().col(e.i);
      const auto v = b.svd.matrixV().col(e.i);
      Eigen::RowVectorXd coef = Eigen::RowVectorXd::Zero(nm);
      for (size_t i = 0; i < p.rows.size(); ++i) coef += u[(Index)i] * w.Jm.row(p.rows[i]);
      coef /= e.s;
      for (size_t j = 0; j < p.cols.size(); ++j) {
        const Index kp = p.cols[j];
        tangent.row(spec.passive_v[kp]) -= (v[(Index)j] / w.col_norm[kp]) * coef;
      }
    }
    // the least solution, piece by piece (their columns are disjoint): the span of D V
    // is that of each piece's singular vectors among the k kept
    for (size_t piece = 0; piece < svd_pieces.size(); ++piece) {
      const Block &p = svd_pieces[piece];
      const BlockWork &b = w.pieces[piece];
      const Index n = (Index)p.cols.size();
      Index kept = 0;
      for (Index t = 0; t < k; ++t) kept += w.values_desc[(size_t)t].piece == piece;
      if (kept == 0) continue;
      w.least_rows.resize(n, kept);
      w.least_x.resize(n, nm);
      for (Index t = 0, c = 0; t < k; ++t) {
        const PieceValue &e = w.values_desc[(size_t)t];
        if (e.piece != piece) continue;
        for (Index j = 0; j < n; ++j)
          w.least_rows(j, c) = b.svd.matrixV()(j, e.i) * w.col_norm[p.cols[(size_t)j]];
        ++c;
      }
      for (Index j = 0; j < n; ++j) w.least_x.row(j) = tangent.row(spec.passive_v[p.cols[(size_t)j]]);
      least_norm(w);
      for (Index j = 0; j < n; ++j) tangent.row(spec.passive_v[p.cols[(size_t)j]]) = w.least_x.row(j);
    }
  }

  // conditioning.py's _least_norm: w.least_x projected onto the span of w.least_rows'
  // columns (D V: the row space of the passive block at its rank), in place. Of the
  // solutions that differ by idle motions, the least in the plain norm of v; the unit
  // columns' own solution is least in |D x| and spun a rod whose ball-joint axis lies
  // nearly along it at 1e4 rad/s per rad/s of the motors (reachy_mini).
  // Q_c Q_c^T x as Q diag(I_c, 0) Q^T x, the reflectors applied in place: forming Q_c
  // took a heap allocation per piece and call. applyThisOnTheLeft with a workspace is
  // Eigen's own (public, documented internal) path of Q * x; below its block size (48
  // reflectors; a piece keeps at most its rank) it allocates nothing.
  static void least_norm(Workspace &w) {
    w.least_qr.compute(w.least_rows);
    const Index n = w.least_rows.rows(), c = std::min(n, w.least_rows.cols());
    const auto Q = w.least_qr.householderQ();
    Q.adjoint().applyThisOnTheLeft(w.least_x, w.least_work);  // Q^T x
    w.least_x.bottomRows(n - c).setZero();
    Q.applyThisOnTheLeft(w.least_x, w.least_work);
  }

  // How the passive block is factorised, in words (tests and benchmarks read it):
  // "svd" (not square), "dense" (one LU), or its pieces as "dense N" / "band N kl KL ku KU"
  // / "triangular N (sizes of its diagonal blocks)".
  std::string factorisation() const {
    if (!spec.square)
      return svd_pieces.empty() ? "svd" : "svd of " + std::to_string(svd_pieces.size()) + " pieces";
    if (blocks.empty()) return "dense";
    std::string out;
    for (size_t k = 0; k < blocks.size(); ++k) {
      if (k) out += ", ";
      const std::string n = std::to_string(blocks[k].rows.size());
      if (pattern_path && triangular[k])
        out += "triangular " + n + " (" + tplans[k].sizes() + ")";
      else if (pattern_path && banded[k])
        out += "band " + n + " kl " + std::to_string(plans[k].kl) + " ku " +
               std::to_string(plans[k].ku);
      else
        out += "dense " + n;
    }
    return out;
  }

  // Every square piece of two or more rows is factorised as a band: measured faster than
  // the dense LU from the 1-layer stack's 9 x 9 block up (19.9 against 23.1 us a warm
  // call, 2 layers 24.6 against 32.6), since the fill reads only the pattern's entries and
  // no step copies the whole rows x nv Jacobian; from 4 layers on the band's
  // n kl (kl + ku) operations also beat the dense n^3 / 3.
  static bool cheaper_as_band(const BandPlan &p) { return p.n >= 2; }

  // -- the reduced Newton corrector (LoopSolver.solve_reduced) ----------------------------
  // From q_guess, motors held at w.held; leaves the answer in w.q, its residual in w.r and
  // its Jacobian in w.J (rows x nv). Returns (gap, angle, iterations, converged).
  Judged correct(Workspace &w, const VectorXd &q_from, const Tolerance &tol,
                 int max_iter) const {
    Data &data = w.data;
    w.evaluated = false;
    w.q = q_from;
    set_held(w, w.q);
    pinocchio::forwardKinematics(model, data, w.q);
    residuals(data, w.q, w.r);
    double m = merit(w.r);
    int it = 0;
    while (!closed(w.r, tol) && it < max_iter) {
      ++it;
      pinocchio::computeJointJacobians(model, data);
      jacobian(data, w.J, true);
      w.rb = w.r.cwiseProduct(row_weight);
      if (pattern_path) {
        step_solve_pattern(w, w.rb, w.dvp);
      } else if (!svd_pieces.empty()) {
        damped_pieces(w, w.rb, spec.rank, w.dvp);
      } else {
        for (Index k = 0; k < np; ++k)
          w.Jp.col(k) = w.J.col(spec.passive_v[k]).cwiseProduct(row_weight);
        step_solve(w, w.Jp, w.rb, w.dvp);
      }
      w.dv.setZero();
      for (Index k = 0; k < np; ++k) w.dv[spec.passive_v[k]] = -w.dvp[k];
      const double m_try = line_search(
          w.q, w.dv, w.held, m, w.dv_alpha, w.q_try, w.r_try,
          [&](const VectorXd &x, VectorXd &res) {
            pinocchio::forwardKinematics(model, data, x);
            residuals(data, x, res);
          });
      if (!(m_try < m) && !closed(w.r_try, tol)) {
        // No progress: Python keeps q but its Jacobian is the trial's; unconverged anyway.
        Judged j;
        errors(w.r, j.gap, j.angle);
        j.iterations = it;
        j.converged = false;
        return j;
      }
      w.q.swap(w.q_try);
      w.r.swap(w.r_try);
      m = m_try;
    }
    Judged j;
    errors(w.r, j.gap, j.angle);
    j.iterations = it;
    j.converged = j.gap <= tol.length && j.angle <= tol.angle;
    // The Jacobian at the answer (data holds its forward kinematics).
    pinocchio::computeJointJacobians(model, data);
    jacobian(data, w.J);
    w.q_evaluated = w.q;
    w.evaluated = true;
    wrap(w.q);
    return j;
  }

  void set_held(const Workspace &w, VectorXd &q) const { set_held(w.held, q); }

  // The motors' q entries of q set to `held` (held_values' layout).
  void set_held(const VectorXd &held, VectorXd &q) const {
    for (size_t k = 0; k < spec.motor_q.size(); ++k) q[spec.motor_q[k]] = held[(Index)k];
  }

  // LoopSolver._line_search: backtracking on the merit from q along dv (Armijo, halving
  // down to MIN_STEP), the motors reset to `held` at every trial, `evaluate(x, res)` the
  // residual of a trial (and whatever kinematics the caller keeps). Leaves the accepted
  // trial in q_try, its residual in r_try, and returns its merit.
  template <class Evaluate>
  double line_search(const VectorXd &q, const VectorXd &dv, const VectorXd &held, double m,
                     VectorXd &dv_alpha, VectorXd &q_try, VectorXd &r_try,
                     const Evaluate &evaluate) const {
    for (double alpha = 1.0;; alpha *= 0.5) {
      if (alpha == 1.0)
        dv_alpha = dv;
      else
        dv_alpha = alpha * dv;
      pinocchio::integrate(model, q, dv_alpha, q_try);
      set_held(held, q_try);
      evaluate(q_try, r_try);
      const double m_try = merit(r_try);
      if (m_try < m * (1.0 - ARMIJO * alpha) || m_try == 0.0 || alpha < MIN_STEP) return m_try;
    }
  }

  // core.model.limits.wrap: a full-turn revolute that left its range is brought back by whole
  // turns; values inside their range are left untouched.
  void wrap(VectorXd &q) const {
    const double turn = 2.0 * M_PI;
    for (size_t k = 0; k < spec.wrap_q.size(); ++k) {
      const Index i = spec.wrap_q[k];
      const double lo = spec.wrap_lo[(Index)k], hi = model.upperPositionLimit[i];
      const double x = q[i];
      if (x < lo)
        q[i] = x + turn * std::ceil((lo - x) / turn);
      else if (x > hi)
        q[i] = x - turn * std::ceil((x - hi) / turn);
    }
  }

  static double wrap_angle(double x) { return std::atan2(std::sin(x), std::cos(x)); }

  // -- conditioning and tangent (analyse_passive, passive_sign) ---------------------------
  // From w.J at q: rcond, sign, and the tangent dv/dmotors into `tangent` (nv x motors;
  // with_tangent false: a square block's tangent is skipped, `tangent` holds no answer).
  void analyse(Workspace &w, MatrixXd &tangent, double &rcond, int &sign,
               bool with_tangent = true) const {
    tangent.setZero(nv, nm);
    for (Index k = 0; k < nm; ++k) tangent(spec.motor_v[k], k) = 1.0;
    sign = 0;
    if (np == 0) {
      rcond = 1.0;
      return;
    }
    if (pattern_path) {
      analyse_pattern(w, tangent, rcond, sign, with_tangent);
      return;
    }
    if (!spec.square && spec.branch_sign) sign = orientation_sign(w);
    if (!svd_pieces.empty()) {
      analyse_pieces(w, tangent, rcond);
      return;
    }
    w.Jw = row_weight.asDiagonal() * w.J;
    for (Index k = 0; k < nm; ++k) w.Jm.col(k) = w.Jw.col(spec.motor_v[k]);
    for (Index k = 0; k < np; ++k) w.col_norm[k] = w.Jw.col(spec.passive_v[k]).norm();
    unit_scale(w.col_norm);
    for (Index k = 0; k < np; ++k) w.Jp.col(k) = w.Jw.col(spec.passive_v[k]) / w.col_norm[k];
    if (spec.square && !blocks.empty()) {
      rcond = factor_blocks(w, w.Jp);
      if (spec.branch_sign) sign = blocks_sign(w);
      if (!(rcond > 0.0)) {
        rcond = 0.0;
        return;
      }
      if (with_tangent) blocks_tangent(w, tangent);
      return;
    }
    if (spec.square) {
      w.lu.compute(w.Jp);
      rcond = dense_rcond(w.lu, l1_norm(w.Jp));
      if (spec.branch_sign) sign = sign_of(w.lu.determinant());
      if (!(rcond > 0.0)) {
        rcond = 0.0;
        return;
      }
      if (!with_tangent) return;
      w.T.noalias() = w.lu.solve(w.Jm);
      for (Index k = 0; k < np; ++k)
        tangent.row(spec.passive_v[k]) = -w.T.row(k) / w.col_norm[k];
      return;
    }
    w.svd.compute(w.Jp, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VectorXd &s = w.svd.singularValues();
    const Index k = spec.rank;
    if (k == 0 || !(s[0] > 0.0)) {
      rcond = k == 0 ? 1.0 : 0.0;
      return;
    }
    rcond = s[k - 1] / s[0];
    if (rcond > 0.0) {
      MatrixXd coef = w.svd.matrixU().leftCols(k).transpose() * w.Jm;
      for (Index i = 0; i < k; ++i) coef.row(i) /= s[i];
      w.T.noalias() = w.svd.matrixV().leftCols(k) * coef;
      w.least_x.resize(np, nm);
      for (Index i = 0; i < np; ++i) w.least_x.row(i) = -w.T.row(i) / w.col_norm[i];
      w.least_rows = w.col_norm.asDiagonal() * w.svd.matrixV().leftCols(k);
      least_norm(w);
      for (Index i = 0; i < np; ++i) tangent.row(spec.passive_v[i]) = w.least_x.row(i);
    }
  }

  int mode_of(const VectorXd &q) const {
    if (!spec.has_mode_test) return 0;
    double lowest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < spec.mode_a.size(); ++k)
      lowest = std::min(lowest, std::cos(q[spec.mode_a[k]] + q[spec.mode_b[k]]));
    return lowest >= spec.mode_cos ? INSIDE : OUTSIDE;
  }

  bool within_limits(const VectorXd &q) const {
    for (size_t k = 0; k < spec.limit_q.size(); ++k) {
      const double x = q[spec.limit_q[k]];
      if (!(x >= spec.limit_lo[(Index)k] - spec.limit_slack &&
            x <= spec.limit_hi[(Index)k] + spec.limit_slack))
        return false;
    }
    return true;
  }

  // Largest coordinate of the correction from guess to q [rad, sizes] (_jump).
  double jump(Workspace &w, const VectorXd &guess, const VectorXd &q) const {
    pinocchio::difference(model, guess, q, w.tmp_v);
    for (size_t k = 0; k < spec.wrap_v.size(); ++k)
      w.tmp_v[spec.wrap_v[k]] = wrap_angle(w.tmp_v[spec.wrap_v[k]]);
    double worst = 0.0;
    for (Index i = 0; i < nv; ++i) worst = std::max(worst, std::abs(w.tmp_v[i]) / spec.velocity_units[i]);
    return worst;
  }

  // _judge: the checks of one corrector result, in Python's order.
  // `distant`: the motor step from the start is too long to trust a direct solve's branch
  // (forward.py's _distant); `span`: the motor step solved over, for the bend guard of a
  // start without an orientation (0: none).
  void judge(Workspace &w, Judged &j, int requested, int start_sign, bool check_singularity,
             const VectorXd *guess, MatrixXd &tangent, bool with_tangent = true,
             bool distant = false, double span = 0.0) const {
    analyse(w, tangent, j.rcond, j.sign, with_tangent);
    // the correction from the prediction, for the branch guards of the start's branch
    const double moved =
        requested == START_BRANCH && guess != nullptr ? jump(w, *guess, w.q) : 0.0;
    j.mode = mode_of(w.q);
    j.within = within_limits(w.q);
    j.problem = OK;
    j.branch = 0;
    j.moved = moved;
    j.span = span;
    if (!j.converged)
      j.problem = NOT_CONVERGED;
    else if (requested > ANY && j.mode != requested)
      j.problem = MODE;
    else if (spec.respect_limits && !j.within)
      j.problem = LIMITS;
    else if (requested == START_BRANCH && start_sign && j.sign && j.sign != start_sign)
      j.branch = 1;
    else if (moved > JUMP_LIMIT)
      j.branch = 2;
    else if (!start_sign && span > 0.0 && moved > std::max(BEND_RATIO * span, BEND_FLOOR))
      j.branch = 3;
    else if (requested == START_BRANCH && distant)
      j.branch = 4;
    else if (check_singularity && j.rcond < spec.singular_rcond)
      j.problem = SINGULAR;
    if (j.branch) j.problem = BRANCH;
  }

  // -- input checks (core.model.motors.motor_vector) -----------------------------------------------
  bool check_motors(const double *motors, VectorXd &target) const {
    for (Index k = 0; k < nm; ++k) {
      const double b = motors[k];
      if (!std::isfinite(b) || std::abs(b) > spec.motor_bound[k]) return false;
      if (spec.motor_limited[k]) {
        const double slack = spec.limit_slack * spec.motor_units[k];
        if (b < spec.motor_lo[k] - slack || b > spec.motor_hi[k] + slack) return false;
        target[k] = std::min(std::max(b, spec.motor_lo[k]), spec.motor_hi[k]);
      } else {
        target[k] = b;
      }
    }
    return true;
  }

  void motor_values(const VectorXd &q, VectorXd &out) const {
    Index iq = 0;
    for (Index k = 0; k < nm; ++k) {
      if (spec.motor_continuous[k]) {
        out[k] = std::atan2(q[spec.motor_q[iq + 1]], q[spec.motor_q[iq]]);
        iq += 2;
      } else {
        out[k] = q[spec.motor_q[iq]];
        iq += 1;
      }
    }
  }

  // Motor differences, the continuous motors' wrapped into (-pi, pi] (motors.motor_difference).
  void wrap_motors(VectorXd &difference) const {
    for (Index k = 0; k < nm; ++k)
      if (spec.motor_continuous[k]) difference[k] = wrap_angle(difference[k]);
  }

  // Largest motor change of a step [rad, or sizes for prismatic motors] (forward.py's _span).
  double motor_span(const VectorXd &step) const {
    double span = 0.0;
    for (Index k = 0; k < nm; ++k) span = std::max(span, std::abs(step[k]) / spec.motor_units[k]);
    return span;
  }

  void held_values(const VectorXd &target, VectorXd &held) const {
    Index iq = 0;
    for (Index k = 0; k < nm; ++k) {
      if (spec.motor_continuous[k]) {
        held[iq++] = std::cos(target[k]);
        held[iq++] = std::sin(target[k]);
      } else {
        held[iq++] = target[k];
      }
    }
  }

  // -- one forward-kinematics call (forward.forward_kinematics, happy path) ---------------
  int solve(Workspace &w, const Request &req) const {
    if (!check_motors(req.motors, w.target)) return BAD_INPUT;
    const Tolerance tol{req.tol_length, req.tol_angle};
    int start_sign;
    if (req.start_q == nullptr) {
      w.q_start = spec.q_home;
      w.start_tangent = spec.home_tangent;
      start_sign = spec.home_sign;
    } else {
      w.q_start = Eigen::Map<const VectorXd>(req.start_q, nq);
      if (!w.q_start.allFinite()) return BAD_INPUT;
      if (req.start_tangent != nullptr) {
        w.start_tangent = Eigen::Map<const RowMatrixXd>(req.start_tangent, nv, nm);
        start_sign = req.start_sign;
      } else {  // a raw configuration: its tangent and orientation (_analyse)
        pinocchio::computeJointJacobians(model, w.data, w.q_start);
        jacobian(w.data, w.J);
        double rc;
        analyse(w, w.start_tangent, rc, start_sign);
      }
    }
    motor_values(w.q_start, w.step);
    w.step = w.target - w.step;
    wrap_motors(w.step);
    w.predicted.noalias() = w.start_tangent * w.step;
    bool seeded = false;  // by the family's prediction
    if (req.guess != nullptr) {
      w.q_guess = Eigen::Map<const VectorXd>(req.guess, nq);
      if (!w.q_guess.allFinite()) return BAD_INPUT;
      seeded = true;
    } else if (req.predict && req.start_q == nullptr && spec.predictor) {
      w.q_guess = spec.q_home;
      seeded = spec.predictor->predict(spec.predictor->context, w.target.data(),
                                       w.q_guess.data()) != 0 &&
               w.q_guess.allFinite();
    }
    bool closed_form = seeded;  // the guess is the family's closed form (forward.py's seeded)
    if (!seeded) {
      w.dv_alpha = w.predicted;
      if (req.last_step != nullptr && req.last_correction != nullptr) curvature(w, req);
      pinocchio::integrate(model, w.q_start, w.dv_alpha, w.q_guess);
      if (req.predict && req.start_q != nullptr && spec.predictor)
        closed_form = closed_form_guess(w);
    }
    // without a classifier, only a short step from the start's tangent keeps its branch
    const bool trusted = req.requested != START_BRANCH || closed_form;
    const double span = trusted ? 0.0 : motor_span(w.step);
    const bool distant = span > CONTINUATION_STEP;
    held_values(w.target, w.held);
    Judged j = correct(w, w.q_guess, tol, req.max_iter);
    judge(w, j, req.requested, start_sign, req.check_singularity, &w.q_guess, w.tangent,
          req.answer_tangent, distant, span);
    w.out = j;
    // A refusal is worded by Python from the attempts (forward.py's _failure) only where
    // Python's path makes the same ones: not for a warm start whose first-order prediction
    // kept the solve off the family's closed form (Python then tries the closed form too).
    const bool record = req.record_attempts &&
                        !(req.start_q != nullptr && req.predict && spec.predictor && !closed_form);
    w.attempts.clear();
    w.origins = 0;
    if (j.problem != OK && record) w.attempts.push_back(Attempt{j, w.q});
    if (j.problem != OK) {
      // Continuation along the straight motor path from the start, then from home
      // (forward.py: the origins that are in the requested mode and within limits, home
      // only when it is not the start), except after a singular attempt from the family's
      // prediction (forward.py's rule: the continuation can only stall before that
      // configuration).
      int iterations = j.iterations;
      bool found = false;
      const bool settled = seeded && j.problem == SINGULAR;
      // forward.py's rule: not home again when the start is home (a cold call, or home
      // with home's orientation: the same path, failing the same way); a continuation
      // from there is called home's.
      const bool at_home =
          req.start_q == nullptr || (start_sign == spec.home_sign && w.q_start == spec.q_home);
      for (int o = 0; o < 2 && !found && !settled; ++o) {
        const bool home = o == 1;
        if (home && at_home) break;
        const VectorXd &origin = home ? spec.q_home : w.q_start;
        if (!start_acceptable(origin, req.requested)) continue;
        int spent = 0;
        ++w.origins;
        Attempt end;
        Judged c = continuation(w, origin, tol, req.max_iter, req.requested,
                                home ? spec.home_sign : start_sign, req.check_singularity,
                                spent, end);
        iterations += spent;
        if (c.problem == OK) {
          j = c;
          found = true;
        } else {
          w.out = c;
          if (record) {
            end.judged = c;
            end.q = w.q;
            end.from_home = home || at_home;
            w.attempts.push_back(std::move(end));
          }
        }
      }
      if (!found) {  // the last attempt's checks, with every attempt's iterations
        w.out.iterations = iterations;
        return w.out.problem;
      }
      w.attempts.clear();  // an answer: a later refusal (its re-check) is Python's
      j.iterations = iterations;
    }
    polish(w, j, tol, req.requested, start_sign, req.answer_tangent);
    if (!recheck(w, tol, req.requested)) return RECHECK;
    if (req.check_singularity && j.rcond < spec.singular_rcond) return SINGULAR;
    w.out = j;
    if (req.keep_correction) {
      w.out_step = w.step;
      pinocchio::difference(model, w.q_start, w.q, w.out_correction);
      w.out_correction -= w.predicted;
    }
    return OK;
  }

  // forward.py's _agrees: a warm start's first-order prediction (w.q_guess) gives way to
  // the family's closed form where the two agree within PREDICTION_AGREEMENT.
  // Returns whether it did.
  bool closed_form_guess(Workspace &w) const {
    w.q_try = spec.q_home;
    if (spec.predictor->predict(spec.predictor->context, w.target.data(), w.q_try.data()) == 0 ||
        !w.q_try.allFinite())
      return false;
    if (jump(w, w.q_guess, w.q_try) > PREDICTION_AGREEMENT) return false;
    w.q_guess.swap(w.q_try);
    return true;
  }

  // _start_acceptable: a continuation may start here.
  bool start_acceptable(const VectorXd &q, int requested) const {
    if (requested > ANY && mode_of(q) != requested) return false;
    return !spec.respect_limits || within_limits(q);
  }

  // _continuation: follow the straight motor path from `origin` to w.target, predicting
  // each step along the closed-loop tangent, correcting it, and halving a step that fails
  // (changes mode, leaves the limits, comes near a singularity). On success the answer is
  // in w.q, w.tangent and w.J (as after correct and judge); `spent`: iterations.
  // A failure says how it ended in `end` (its end, s and at_target).
  Judged continuation(Workspace &w, const VectorXd &origin, const Tolerance &tol, int max_iter,
                      int requested, int sign, bool check_singularity, int &spent,
                      Attempt &end) const {
    const Tolerance path_tol{PATH_TOLERANCE * spec.scale, PATH_TOLERANCE};
    motor_values(origin, w.path_held0);
    w.path_span = w.target - w.path_held0;  // continuous motors: the shorter way round
    wrap_motors(w.path_span);
    held_values(w.path_held0, w.held);
    Judged current = correct(w, origin, path_tol, max_iter);
    judge(w, current, requested, sign, true, nullptr, w.tangent);
    spent = current.iterations;
    if (current.problem != OK) {
      end.end = NO_START;
      end.at_target = false;
      return current;
    }
    w.path_q = w.q;
    w.path_tangent = w.tangent;
    const double span = motor_span(w.path_span);
    const double widest = span == 0.0 ? 1.0 : CONTINUATION_STEP / span;
    double h = std::min(1.0, widest), s = 0.0;
    int halvings = 0;
    while (true) {
      const double s_next = std::min(1.0, s + h);
      const bool last = s_next >= 1.0;
      if (last)
        w.path_goal = w.target;
      else
        w.path_goal = w.path_held0 + w.path_span * s_next;
      motor_values(w.path_q, w.path_values);
      w.path_values = w.path_goal - w.path_values;
      wrap_motors(w.path_values);
      w.dv_alpha.noalias() = w.path_tangent * w.path_values;
      pinocchio::integrate(model, w.path_q, w.dv_alpha, w.path_guess);
      held_values(w.path_goal, w.held);
      Judged step = correct(w, w.path_guess, last ? tol : path_tol, max_iter);
      spent += step.iterations;
      // Intermediate steps must stay regular even when the caller does not check.
      judge(w, step, requested, sign, check_singularity || !last, &w.path_guess, w.tangent, true,
            false, motor_span(w.path_values));
      if (step.problem != OK) {
        if (++halvings > MAX_HALVINGS) {
          end.end = STALLED;
          end.s = s;
          end.at_target = last;
          return step;
        }
        h *= 0.5;
        continue;
      }
      halvings = std::max(0, halvings - 1);
      if (last) {
        held_values(w.target, w.held);
        return step;
      }
      s = s_next;
      w.path_q = w.q;
      w.path_tangent = w.tangent;
      h = std::min(2.0 * h, widest);
    }
  }

  // _curvature: the previous step's correction scaled by (|step| / |last step|)^2.
  void curvature(Workspace &w, const Request &req) const {
    const Eigen::Map<const VectorXd> last(req.last_step, nm);
    const double n_last = std::sqrt(last.dot(last)), n_step = std::sqrt(w.step.dot(w.step));
    if (n_last == 0.0 || n_step == 0.0 || last.dot(w.step) < 0.9 * n_last * n_step) return;
    const double ratio = n_step / n_last;
    if (!(ratio < 2.0)) return;
    w.dv_alpha += Eigen::Map<const VectorXd>(req.last_correction, nv) * (ratio * ratio);
  }

  // _polish: tighten the closure of an ill-conditioned answer in proportion.
  void polish(Workspace &w, Judged &j, const Tolerance &tol, int requested, int start_sign,
              bool with_tangent) const {
    if (!(0.0 < j.rcond && j.rcond < POLISH_RCOND)) return;
    const double factor = j.rcond / POLISH_RCOND;
    const Tolerance tighter{std::max(tol.length * factor, CLOSURE_FLOOR * spec.scale),
                            std::max(tol.angle * factor, CLOSURE_FLOOR)};
    if (j.gap <= tighter.length && j.angle <= tighter.angle) return;
    w.q_best = w.q;
    w.best_tangent = w.tangent;
    const Judged before = j;
    Judged p = correct(w, w.q_best, tighter, POLISH_ITERATIONS);
    const bool keep = p.residual() >= before.residual() ||
                      !(p.gap <= tol.length && p.angle <= tol.angle);
    if (!keep) {
      p.converged = true;
      judge(w, p, requested, start_sign, false, nullptr, w.tangent, with_tangent);
      if (p.problem == OK) {
        p.iterations = before.iterations + p.iterations;
        j = p;
        return;
      }
    }
    w.q = w.q_best;  // keep the answer before the polish
    w.tangent = w.best_tangent;
    j.iterations = before.iterations + p.iterations;
  }

  // _recheck: the answer once more from scratch (leaves its forward kinematics in data).
  // When the last correct() evaluated exactly these values of q (bit for bit: no wrap,
  // no polish or continuation step since), data and w.r hold their kinematics and
  // residual, computed from scratch by the same functions, and are taken as they are
  // (a cold solve closed by its prediction: a double-layer batch row 13 % cheaper).
  bool recheck(Workspace &w, const Tolerance &tol, int requested) const {
    const bool evaluated = w.evaluated && w.q == w.q_evaluated;
    if (!evaluated) {
      pinocchio::forwardKinematics(model, w.data, w.q);
      residuals(w.data, w.q, w.r_try);
    }
    if (!closed(evaluated ? w.r : w.r_try, tol)) return false;
    VectorXd &values = w.values;
    motor_values(w.q, values);
    double worst = 0.0, unit = 0.0;
    for (Index k = 0; k < nm; ++k) {
      double off = values[k] - w.target[k];
      if (spec.motor_continuous[k]) off = wrap_angle(off);
      worst = std::max(worst, std::abs(off));
      unit = std::max(unit, spec.motor_units[k]);
    }
    if (nm && worst > MOTOR_RECHECK * unit) return false;
    if (requested > ANY && mode_of(w.q) != requested) return false;
    if (spec.respect_limits && !within_limits(w.q)) return false;
    return true;
  }

  // World placement of a frame at the last answer (data holds its kinematics).
  SE3 frame_placement(Workspace &w, Index frame) const {
    return pinocchio::updateFramePlacement(model, w.data, (pinocchio::FrameIndex)frame);
  }

 private:
  // The blocks must partition the rows and the passive columns into square pieces; the
  // sign of the permutation that puts them on the diagonal (det A = parity prod det A_k).
  int check_blocks() const {
    if (spec.blocks.empty()) return 1;
    if (!spec.square) throw std::invalid_argument("blocks of a passive block that is not square");
    IndexVector row_order, col_order;
    for (const auto &b : spec.blocks) {
      if (b.rows.size() != b.cols.size() || b.rows.empty())
        throw std::invalid_argument("a passive block that is not square");
      row_order.insert(row_order.end(), b.rows.begin(), b.rows.end());
      col_order.insert(col_order.end(), b.cols.begin(), b.cols.end());
    }
    auto parity = [](const IndexVector &p, Index n) {
      if ((Index)p.size() != n) throw std::invalid_argument("blocks do not cover the passive block");
      std::vector<char> seen((size_t)n, 0);
      for (Index i : p) {
        if (i < 0 || i >= n || seen[(size_t)i]) throw std::invalid_argument("blocks overlap");
        seen[(size_t)i] = 1;
      }
      int sign = 1;
      std::vector<char> done((size_t)n, 0);
      for (Index i = 0; i < n; ++i) {
        if (done[(size_t)i]) continue;
        Index length = 0;
        for (Index j = i; !done[(size_t)j]; j = p[(size_t)j]) {
          done[(size_t)j] = 1;
          ++length;
        }
        if (length % 2 == 0) sign = -sign;
      }
      return sign;
    };
    return parity(row_order, rows) * parity(col_order, np);
  }

  void check_indices() const {
    auto in = [](Index i, Index n) { return i >= 0 && i < n; };
    for (auto i : spec.motor_q)
      if (!in(i, nq)) throw std::invalid_argument("motor q index outside the model");
    for (auto i : spec.motor_v)
      if (!in(i, nv)) throw std::invalid_argument("motor v index outside the model");
    for (auto i : spec.passive_v)
      if (!in(i, nv)) throw std::invalid_argument("passive v index outside the model");
    for (const auto &c : spec.couplings)
      if (!in(c.follower_q, nq) || !in(c.leader_q, nq) || !in(c.follower_v, nv) ||
          !in(c.leader_v, nv))
        throw std::invalid_argument("coupling index outside the model");
    for (auto i : spec.wrap_q)
      if (!in(i, nq)) throw std::invalid_argument("wrap index outside the model");
    for (auto i : spec.wrap_v)
      if (!in(i, nv)) throw std::invalid_argument("wrap index outside the model");
    for (auto i : spec.limit_q)
      if (!in(i, nq)) throw std::invalid_argument("limit index outside the model");
    for (auto i : spec.mode_a)
      if (!in(i, nq)) throw std::invalid_argument("mode index outside the model");
    for (auto i : spec.mode_b)
      if (!in(i, nq)) throw std::invalid_argument("mode index outside the model");
    if (spec.mode_a.size() != spec.mode_b.size())
      throw std::invalid_argument("mode pairs differ in length");
    if (spec.q_home.size() != nq || spec.home_tangent.rows() != nv ||
        spec.home_tangent.cols() != nm || spec.velocity_units.size() != nv)
      throw std::invalid_argument("home configuration or tangent of the wrong shape");
    if ((Index)spec.motor_continuous.size() != nm || spec.motor_units.size() != nm ||
        spec.motor_lo.size() != nm || spec.motor_hi.size() != nm ||
        (Index)spec.motor_limited.size() != nm || spec.motor_bound.size() != nm)
      throw std::invalid_argument("motor arrays of the wrong length");
    if (!(spec.scale > 0.0)) throw std::invalid_argument("scale must be positive");
    if (!(spec.singular_rcond > 0.0)) throw std::invalid_argument("singular_rcond must be positive");
    if (!(spec.limit_slack >= 0.0)) throw std::invalid_argument("limit_slack must be >= 0");
    if (spec.predictor != nullptr &&
        (spec.predictor->predict == nullptr || spec.predictor->motors != nm ||
         spec.predictor->nq != nq))
      throw std::invalid_argument("the predictor is for another number of motors or nq");
  }
};

}  // namespace rsrkit_native
