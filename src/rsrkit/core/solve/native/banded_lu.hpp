// banded_lu.hpp -- a square sparse block factorised as a band (fk_engine.hpp's large blocks).
//
// The passive block of a chain of loops (an N-layer stack: each layer's loops touch its
// own joints and, through the couplings, the layer below) is sparse with a structure
// that some ordering of its rows and columns turns into a narrow band. `band_order`
// finds that ordering once per mechanism (Cuthill-McKee on the graph of rows and
// columns sharing an entry); `BandedLU` factorises the permuted block with partial
// pivoting inside the band (LAPACK's dgbtf2 scheme), in O(n kl (kl + ku)) instead of the
// dense O(n^3): partial pivoting on a band picks the same pivots as on the dense
// permuted matrix (the entries below the band are zero), so the factors are the dense
// LU's, only cheaper. `inverse_norm1_estimate` is Eigen's estimate of |A^-1|_1
// (PartialPivLU::rcond: Higham's algorithms 4.1 and 5.1, Eigen/src/Core/
// ConditionEstimator.h) written against any solve, so a band's conditioning is the very
// quantity the dense LU reports, evaluated in the block's own row and column order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace rsrkit_native {

// How a square block's rows and columns are ordered into a band, and the band's widths.
struct BandPlan {
  Eigen::Index n = 0, kl = 0, ku = 0;          // size, lower and upper bandwidth
  std::vector<Eigen::Index> row_order, col_order;  // band position -> block-local index
  std::vector<Eigen::Index> row_pos, col_pos;      // block-local index -> band position
  int parity = 1;  // sign of the two permutations (det of the band = parity det(block))
  // Per band column: (band row, block-local row) of every entry that can be nonzero.
  std::vector<std::vector<std::pair<Eigen::Index, Eigen::Index>>> entries;
};

// Sign of a permutation given as a list (position -> index).
inline int permutation_sign(const std::vector<Eigen::Index> &p) {
  std::vector<char> done(p.size(), 0);
  int sign = 1;
  for (size_t i = 0; i < p.size(); ++i) {
    if (done[i]) continue;
    size_t length = 0;
    for (size_t j = i; !done[j]; j = (size_t)p[j]) {
      done[j] = 1;
      ++length;
    }
    if (length % 2 == 0) sign = -sign;
  }
  return sign;
}

// The band ordering of a square block from its pattern (per block-local row, the local
// columns it can touch): breadth-first (Cuthill-McKee) over rows and columns joined by an
// entry, from a pseudo-peripheral row, neighbours by increasing degree; rows and columns
// take their positions in the order they are reached.
inline BandPlan band_order(const std::vector<std::vector<Eigen::Index>> &row_cols) {
  using Eigen::Index;
  BandPlan plan;
  const Index n = (Index)row_cols.size();
  plan.n = n;
  std::vector<std::vector<Index>> adj((size_t)(2 * n));  // rows 0..n-1, columns n..2n-1
  for (Index i = 0; i < n; ++i)
    for (Index j : row_cols[(size_t)i]) {
      adj[(size_t)i].push_back(n + j);
      adj[(size_t)(n + j)].push_back(i);
    }
  for (auto &a : adj) {
    std::sort(a.begin(), a.end(), [&](Index x, Index y) {
      return adj[(size_t)x].size() != adj[(size_t)y].size()
                 ? adj[(size_t)x].size() < adj[(size_t)y].size()
                 : x < y;
    });
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<Index> order, level((size_t)(2 * n), -1);
  auto bfs = [&](Index start, std::vector<Index> &out) {  // out: the visit order
    const size_t first = out.size();
    level[(size_t)start] = 0;
    out.push_back(start);
    for (size_t k = first; k < out.size(); ++k)
      for (Index m : adj[(size_t)out[k]])
        if (level[(size_t)m] < 0) {
          level[(size_t)m] = level[(size_t)out[k]] + 1;
          out.push_back(m);
        }
  };
  for (Index seed = 0; seed < 2 * n; ++seed) {
    if (level[(size_t)seed] >= 0) continue;
    // The component's lowest-degree node, then (once) the lowest-degree node of the
    // last level reached from it: a pseudo-peripheral start.
    std::vector<Index> trial;
    bfs(seed, trial);
    Index start = seed;
    for (Index m : trial)
      if (adj[(size_t)m].size() < adj[(size_t)start].size()) start = m;
    for (Index m : trial) level[(size_t)m] = -1;
    trial.clear();
    bfs(start, trial);
    const Index deepest = level[(size_t)trial.back()];
    Index far = trial.back();
    for (Index m : trial)
      if (level[(size_t)m] == deepest && adj[(size_t)m].size() < adj[(size_t)far].size()) far = m;
    for (Index m : trial) level[(size_t)m] = -1;
    bfs(far, order);
  }
  plan.row_pos.assign((size_t)n, 0);
  plan.col_pos.assign((size_t)n, 0);
  for (Index m : order) {
    if (m < n) {
      plan.row_pos[(size_t)m] = (Index)plan.row_order.size();
      plan.row_order.push_back(m);
    } else {
      plan.col_pos[(size_t)(m - n)] = (Index)plan.col_order.size();
      plan.col_order.push_back(m - n);
    }
  }
  plan.entries.assign((size_t)n, {});
  for (Index i = 0; i < n; ++i)
    for (Index j : row_cols[(size_t)i]) {
      const Index r = plan.row_pos[(size_t)i], c = plan.col_pos[(size_t)j];
      plan.kl = std::max(plan.kl, r - c);
      plan.ku = std::max(plan.ku, c - r);
      plan.entries[(size_t)c].emplace_back(r, i);
    }
  for (auto &e : plan.entries) std::sort(e.begin(), e.end());
  plan.parity = permutation_sign(plan.row_order) * permutation_sign(plan.col_order);
  return plan;
}

// LU with partial pivoting of an n x n band matrix (kl below, ku above the diagonal),
// in LAPACK's band storage: A(i, j) at ab(kl + ku + i - j, j), the top kl rows holding the
// fill that row interchanges bring into U.
class BandedLU {
 public:
  using Index = Eigen::Index;

  void resize(Index n, Index kl, Index ku) {
    n_ = n;
    kl_ = kl;
    kv_ = kl + ku;
    ku_ = ku;
    ab_.setZero(2 * kl + ku + 1, n);
    piv_.assign((size_t)n, 0);
    inv_.assign((size_t)n, 0.0);
  }
  void clear() { ab_.setZero(); }
  double &at(Index i, Index j) { return ab_(kv_ + i - j, j); }
  double at(Index i, Index j) const { return ab_(kv_ + i - j, j); }
  Index size() const { return n_; }

  // Factorise in place; false when a pivot is exactly zero (then the matrix is singular).
  bool factor() {
    regular_ = true;
    swaps_ = 0;
    Index ju = 0;  // the last column that U reaches so far
    for (Index j = 0; j < n_; ++j) {
      const Index km = std::min(kl_, n_ - 1 - j);
      Index p = 0;
      double best = std::abs(at(j, j));
      for (Index i = 1; i <= km; ++i) {
        const double v = std::abs(at(j + i, j));
        if (v > best) {
          best = v;
          p = i;
        }
      }
      piv_[(size_t)j] = j + p;
      if (!(best > 0.0)) {  // zero (or NaN) column: singular, as LAPACK carries on
        regular_ = false;
        continue;
      }
      ju = std::max(ju, std::min(j + ku_ + p, n_ - 1));
      if (p != 0) {
        ++swaps_;
        for (Index c = j; c <= ju; ++c) std::swap(at(j, c), at(j + p, c));
      }
      if (km == 0) continue;
      const double scale = 1.0 / at(j, j);  // as dgbtf2: a multiplication per entry
      double *lower = &at(j + 1, j);          // contiguous: rows j+1..j+km of column j
      for (Index i = 0; i < km; ++i) lower[i] *= scale;
      for (Index c = j + 1; c <= ju; ++c) {
        const double u = at(j, c);
        if (u == 0.0) continue;
        double *target = &at(j + 1, c);
        for (Index i = 0; i < km; ++i) target[i] -= lower[i] * u;
      }
    }
    for (Index j = 0; j < n_; ++j) inv_[(size_t)j] = 1.0 / at(j, j);
    return regular_;
  }

  bool regular() const { return regular_; }

  // b = A^-1 b (in band order).
  template <class Vector>
  void solve(Vector &b) const {
    double *__restrict x = b.data();
    const double *__restrict ab = ab_.data();
    const Index ld = ab_.rows();
    for (Index j = 0; j < n_; ++j) {
      const Index km = std::min(kl_, n_ - 1 - j), p = piv_[(size_t)j];
      if (p != j) std::swap(x[p], x[j]);
      const double xj = x[j];
      if (xj == 0.0) continue;
      const double *__restrict l = ab + j * ld + kv_ + 1;  // rows j+1..j+km of column j
      double *__restrict y = x + j + 1;
      for (Index i = 0; i < km; ++i) y[i] -= l[i] * xj;
    }
    for (Index j = n_ - 1; j >= 0; --j) {
      const double *__restrict col = ab + j * ld;
      x[j] *= inv_[(size_t)j];
      const double xj = x[j];
      if (xj == 0.0) continue;
      const Index top = std::max<Index>(0, j - kv_), m = j - top;
      const double *__restrict u = col + kv_ - m;  // rows top..j-1 of column j
      double *__restrict y = x + top;
      for (Index i = 0; i < m; ++i) y[i] -= u[i] * xj;
    }
  }

  // b = A^-T b (in band order).
  template <class Vector>
  void solve_transpose(Vector &b) const {
    double *__restrict x = b.data();
    const double *__restrict ab = ab_.data();
    const Index ld = ab_.rows();
    for (Index j = 0; j < n_; ++j) {
      const double *__restrict col = ab + j * ld;
      const Index top = std::max<Index>(0, j - kv_), m = j - top;
      const double *__restrict u = col + kv_ - m;
      const double *__restrict y = x + top;
      double s = 0.0;
      for (Index i = 0; i < m; ++i) s += u[i] * y[i];
      x[j] = (x[j] - s) * inv_[(size_t)j];
    }
    for (Index j = n_ - 1; j >= 0; --j) {
      const Index km = std::min(kl_, n_ - 1 - j);
      const double *__restrict l = ab + j * ld + kv_ + 1;
      const double *__restrict y = x + j + 1;
      double s = 0.0;
      for (Index i = 0; i < km; ++i) s += l[i] * y[i];
      x[j] -= s;
      const Index p = piv_[(size_t)j];
      if (p != j) std::swap(x[p], x[j]);
    }
  }

  // Sign of the determinant of the band (0 when singular).
  int determinant_sign() const {
    if (!regular_) return 0;
    int s = swaps_ % 2 ? -1 : 1;
    for (Index j = 0; j < n_; ++j) s *= at(j, j) > 0.0 ? 1 : -1;
    return s;
  }

 private:
  Index n_ = 0, kl_ = 0, ku_ = 0, kv_ = 0;
  Eigen::MatrixXd ab_;
  std::vector<Index> piv_;
  std::vector<double> inv_;  // 1 / u_jj: the solves multiply (a division per row is slow)
  bool regular_ = true;
  Index swaps_ = 0;
};

// The 1-norm of A, its largest column sum of |a_ij| (no temporary: the engines' loops
// allocate nothing).
template <class Matrix>
inline double l1_norm(const Matrix &A) {
  double n = 0.0;
  for (Eigen::Index c = 0; c < A.cols(); ++c) n = std::max(n, A.col(c).cwiseAbs().sum());
  return n;
}

// The sign of x: 1, -1, or 0 (zero or NaN), as of a determinant.
inline int sign_of(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

// conditioning.py's lu_rcond: the reciprocal condition 1 / (|A|_1 |A^-1|_1) reported for an
// LU of an n x n matrix A of 1-norm `norm`, from the LU's estimate and its pivots
// (`pivot(j)`: u_jj). Eigen's estimate solves with the factors and returns any number once
// a pivot is zero or not finite: such a factorisation gives 0. Otherwise the smaller of the
// estimate and the pivots' bound n sqrt((n + 1) / 2) min|u_jj| / |A|_1 (with partial
// pivoting |l_ij| <= 1, so sigma_min(A) <= |L|_2 min|u_jj|): both are upper bounds of the
// true value, and the bound catches a tiny pivot that the estimate's right-hand sides miss.
template <class Pivot>
inline double lu_rcond(double estimate, Eigen::Index n, const Pivot &pivot, double norm) {
  if (n == 0) return 1.0;
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double u = std::abs(pivot(j));
    if (!(u > 0.0)) return 0.0;  // zero or NaN
    smallest = std::min(smallest, u);
    largest = std::max(largest, u);
  }
  if (!std::isfinite(largest) || !(norm > 0.0)) return 0.0;
  const double bound = (double)n * std::sqrt(((double)n + 1.0) / 2.0) * smallest / norm;
  return estimate >= 0.0 ? std::min(estimate, bound) : 0.0;
}

// lu_rcond of Eigen's PartialPivLU of A (its estimate, lu.rcond()).
template <class LU>
inline double dense_rcond(const LU &lu, double norm) {
  const auto &m = lu.matrixLU();
  return lu_rcond(lu.rcond(), m.rows(), [&](Eigen::Index j) { return m(j, j); }, norm);
}

// Eigen's estimate of |A^-1|_1 (internal::rcond_invmatrix_L1_norm_estimate, step for
// step) from `solve(v)`: v = A^-1 v and `solve_t(v)`: v = A^-T v, for an n x n A.
template <class Solve, class SolveT>
double inverse_norm1_estimate(Eigen::Index n, Solve solve, SolveT solve_t, Eigen::VectorXd &v,
                              Eigen::VectorXd &sign, Eigen::VectorXd &old_sign) {
  using Eigen::Index;
  if (n == 0) return 0.0;
  v.setConstant(n, 1.0 / (double)n);
  solve(v);
  double lower_bound = v.lpNorm<1>();
  if (n == 1) return lower_bound;
  double old_lower_bound = lower_bound;
  Index v_max_abs_index = -1, old_v_max_abs_index = -1;
  sign.resize(n);
  old_sign.resize(n);
  for (int k = 0; k < 4; ++k) {
    for (Index i = 0; i < n; ++i) sign[i] = v[i] < 0.0 ? -1.0 : 1.0;
    if (k > 0 && sign == old_sign) break;
    v = sign;
    solve_t(v);
    v.cwiseAbs().maxCoeff(&v_max_abs_index);
    if (v_max_abs_index == old_v_max_abs_index) break;
    v.setZero();
    v[v_max_abs_index] = 1.0;
    solve(v);
    lower_bound = v.lpNorm<1>();
    if (lower_bound <= old_lower_bound) break;
    old_sign = sign;
    old_v_max_abs_index = v_max_abs_index;
    old_lower_bound = lower_bound;
  }
  double alternating = 1.0;
  for (Index i = 0; i < n; ++i) {
    v[i] = alternating * (1.0 + (double)i / (double)(n - 1));
    alternating = -alternating;
  }
  solve(v);
  const double alternate_lower_bound = (2.0 * v.lpNorm<1>()) / (3.0 * (double)n);
  return std::max(lower_bound, alternate_lower_bound);
}

}  // namespace rsrkit_native
