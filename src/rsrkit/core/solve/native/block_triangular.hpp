// block_triangular.hpp -- a square sparse block in block lower-triangular form (the FK
// engine's and the simulator's passive blocks).
//
// A chain of loops (an N-layer stack: each layer's loops touch its own joints, the
// couplings one joint of the layer below) gives a passive block whose rows and columns
// can be permuted so that each diagonal block is square and touches, beside its own
// columns, only those of the blocks before it: for the double layer, layer 1's loops
// (9 x 9), the three couplings (1 x 1 each), layer 2's loops (9 x 9), instead of 21 x 21.
// `triangular_order` finds that form once per mechanism from the structural pattern: a
// perfect matching of rows to columns (Kuhn's augmenting paths), then the strongly
// connected components (Tarjan) of the rows' graph i -> j where row i touches the column
// matched to row j; Tarjan emits each component after every one it reaches, which is the
// solve order (the Dulmage-Mendelsohn fine decomposition of a square block of full
// structural rank). `TriangularLU` factorises the diagonal blocks and solves forward
// (A x = b) or backward (A^T y = c) block by block: the dense LU's solution to round-off,
// for the cost of the small blocks. Each diagonal block is factorised by banded_lu.hpp's
// LU at full width (partial pivoting, the pivots Eigen's LU picks): for blocks of a few
// rows Eigen's dynamic-size LU and triangular solves cost several times their arithmetic.
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "banded_lu.hpp"  // permutation_sign, lu_rcond, inverse_norm1_estimate

namespace rsrkit_native {

// The block lower-triangular form of an n x n pattern, in block-local indices.
struct TriangularPlan {
  struct Diagonal {
    std::vector<Eigen::Index> rows, cols;  // its rows and the columns matched to them
    std::vector<Eigen::Index> prior;       // earlier blocks' columns its rows touch
  };
  Eigen::Index n = 0;
  std::vector<Diagonal> blocks;  // in solve order; empty: the pattern does not split
  int parity = 1;                // sign of the row and column permutations into that order

  // "9, 1, 1, 1, 9": the diagonal blocks' sizes.
  std::string sizes() const {
    std::string out;
    for (size_t k = 0; k < blocks.size(); ++k)
      out += (k ? ", " : "") + std::to_string(blocks[k].rows.size());
    return out;
  }
};

// The plan of a square pattern (per row, the columns it can touch); no blocks when the
// pattern has no perfect matching (the block is then structurally singular) or is one
// strongly connected component.
inline TriangularPlan triangular_order(const std::vector<std::vector<Eigen::Index>> &row_cols) {
  using Eigen::Index;
  using Indices = std::vector<Index>;
  TriangularPlan plan;
  const Index n = (Index)row_cols.size();
  plan.n = n;
  if (n == 0) return plan;
  for (const auto &cols : row_cols)
    for (Index c : cols)
      if (c < 0 || c >= n) return plan;
  // perfect matching (Kuhn's augmenting paths)
  Indices col_row((size_t)n, -1), row_col((size_t)n, -1);
  std::vector<char> seen;
  std::function<bool(Index)> augment = [&](Index i) {
    for (Index c : row_cols[(size_t)i]) {
      if (seen[(size_t)c]) continue;
      seen[(size_t)c] = 1;
      if (col_row[(size_t)c] < 0 || augment(col_row[(size_t)c])) {
        col_row[(size_t)c] = i;
        row_col[(size_t)i] = c;
        return true;
      }
    }
    return false;
  };
  for (Index i = 0; i < n; ++i) {
    seen.assign((size_t)n, 0);
    if (!augment(i)) return plan;
  }
  // strongly connected components of i -> col_row[c], c in row_cols[i] (Tarjan)
  Indices index((size_t)n, -1), low((size_t)n, 0), stack;
  std::vector<char> on_stack((size_t)n, 0);
  std::vector<Indices> components;
  Index counter = 0;
  std::function<void(Index)> visit = [&](Index i) {
    index[(size_t)i] = low[(size_t)i] = counter++;
    stack.push_back(i);
    on_stack[(size_t)i] = 1;
    for (Index c : row_cols[(size_t)i]) {
      const Index j = col_row[(size_t)c];
      if (index[(size_t)j] < 0) {
        visit(j);
        low[(size_t)i] = std::min(low[(size_t)i], low[(size_t)j]);
      } else if (on_stack[(size_t)j]) {
        low[(size_t)i] = std::min(low[(size_t)i], index[(size_t)j]);
      }
    }
    if (low[(size_t)i] == index[(size_t)i]) {
      Indices comp;
      Index j;
      do {
        j = stack.back();
        stack.pop_back();
        on_stack[(size_t)j] = 0;
        comp.push_back(j);
      } while (j != i);
      std::sort(comp.begin(), comp.end());
      components.push_back(comp);
    }
  };
  for (Index i = 0; i < n; ++i)
    if (index[(size_t)i] < 0) visit(i);
  if (components.size() < 2) return plan;
  Indices block_of_col((size_t)n, -1);
  for (size_t k = 0; k < components.size(); ++k)
    for (Index i : components[k]) block_of_col[(size_t)row_col[(size_t)i]] = (Index)k;
  Indices row_order, col_order;
  for (size_t k = 0; k < components.size(); ++k) {
    TriangularPlan::Diagonal b;
    b.rows = components[k];
    std::vector<char> prior((size_t)n, 0);
    for (Index i : b.rows) {
      b.cols.push_back(row_col[(size_t)i]);
      for (Index c : row_cols[(size_t)i]) {
        if (block_of_col[(size_t)c] > (Index)k) return TriangularPlan{n, {}, 1};  // not Tarjan's order
        if (block_of_col[(size_t)c] < (Index)k) prior[(size_t)c] = 1;
      }
    }
    std::sort(b.cols.begin(), b.cols.end());
    for (Index c = 0; c < n; ++c)
      if (prior[(size_t)c]) b.prior.push_back(c);
    row_order.insert(row_order.end(), b.rows.begin(), b.rows.end());
    col_order.insert(col_order.end(), b.cols.begin(), b.cols.end());
    plan.blocks.push_back(std::move(b));
  }
  plan.parity = permutation_sign(row_order) * permutation_sign(col_order);
  return plan;
}

// The factors of one block in a plan's form, with the buffers of its solves.
class TriangularLU {
 public:
  using Index = Eigen::Index;
  using MatrixXd = Eigen::MatrixXd;
  using VectorXd = Eigen::VectorXd;

  void resize(const TriangularPlan &plan) {
    f_.assign(plan.blocks.size(), Factor{});
    for (size_t k = 0; k < plan.blocks.size(); ++k) {
      const Index m = (Index)plan.blocks[k].rows.size(), e = (Index)plan.blocks[k].prior.size();
      Factor &f = f_[k];
      f.O.setZero(m, e);
      f.t.resize(m);
      f.lu.resize(m, m - 1, m - 1);
    }
    x_.resize(plan.n);
    z_.resize(plan.n);
    pivots_.resize(plan.n);
    colsum_.resize(plan.n);
  }

  // Factorise the block whose entry (local row i, local column j) is entry(i, j), read on
  // the diagonal blocks and their prior columns only (the pattern is zero elsewhere), and
  // return its 1-norm (the largest column sum of |entries|, summed as they are read).
  template <class Entry>
  double factor(const TriangularPlan &plan, const Entry &entry) {
    colsum_.setZero();
    Index at = 0;  // the block's first pivot
    for (size_t k = 0; k < plan.blocks.size(); ++k) {
      const TriangularPlan::Diagonal &b = plan.blocks[k];
      Factor &f = f_[k];
      for (size_t j = 0; j < b.prior.size(); ++j)
        for (size_t i = 0; i < b.rows.size(); ++i)
          colsum_[b.prior[j]] += std::abs(f.O((Index)i, (Index)j) = entry(b.rows[i], b.prior[j]));
      const Index m = (Index)b.rows.size();
      if (m == 1) {  // its entry is its pivot (the LU of a 1 x 1 block)
        pivots_[at++] = f.lu.at(0, 0) = entry(b.rows[0], b.cols[0]);
        colsum_[b.cols[0]] += std::abs(pivots_[at - 1]);
        continue;
      }
      f.lu.clear();
      for (size_t j = 0; j < b.cols.size(); ++j)
        for (size_t i = 0; i < b.rows.size(); ++i)
          colsum_[b.cols[j]] += std::abs(f.lu.at((Index)i, (Index)j) = entry(b.rows[i], b.cols[j]));
      f.lu.factor();
      for (Index j = 0; j < m; ++j) pivots_[at++] = f.lu.at(j, j);
    }
    return plan.n ? colsum_.maxCoeff() : 0.0;
  }

  // v = A^-1 v in place (v: local rows in, local columns out).
  template <class Vector>
  void solve(const TriangularPlan &plan, Vector &v) {
    for (size_t k = 0; k < plan.blocks.size(); ++k) {
      const TriangularPlan::Diagonal &b = plan.blocks[k];
      Factor &f = f_[k];
      const Index m = (Index)b.rows.size();
      double *t = f.t.data();
      for (Index i = 0; i < m; ++i) t[i] = v[b.rows[(size_t)i]];
      for (size_t j = 0; j < b.prior.size(); ++j) {  // t -= O x(prior), column by column
        const double xj = x_[b.prior[j]];
        const double *o = f.O.data() + (Index)j * m;
        for (Index i = 0; i < m; ++i) t[i] -= o[i] * xj;
      }
      if (m == 1)  // a single row (a coupling): its column by a division
        t[0] /= f.lu.at(0, 0);
      else
        f.lu.solve(f.t);
      for (Index j = 0; j < m; ++j) x_[b.cols[(size_t)j]] = t[j];
    }
    for (Index i = 0; i < plan.n; ++i) v[i] = x_[i];
  }

  // v = A^-T v in place (v: local columns in, local rows out): the blocks backwards.
  template <class Vector>
  void solve_transpose(const TriangularPlan &plan, Vector &v) {
    for (Index i = 0; i < plan.n; ++i) x_[i] = v[i];  // the right-hand side, updated
    for (size_t k = plan.blocks.size(); k-- > 0;) {
      const TriangularPlan::Diagonal &b = plan.blocks[k];
      Factor &f = f_[k];
      const Index m = (Index)b.rows.size();
      double *t = f.t.data();
      for (Index j = 0; j < m; ++j) t[j] = x_[b.cols[(size_t)j]];
      if (m == 1)
        t[0] /= f.lu.at(0, 0);
      else
        f.lu.solve_transpose(f.t);
      for (Index i = 0; i < m; ++i) z_[b.rows[(size_t)i]] = t[i];
      for (size_t j = 0; j < b.prior.size(); ++j) {  // x(prior) -= O^T y, column by column
        const double *o = f.O.data() + (Index)j * m;
        double sum = 0.0;
        for (Index i = 0; i < m; ++i) sum += o[i] * t[i];
        x_[b.prior[j]] -= sum;
      }
    }
    for (Index i = 0; i < plan.n; ++i) v[i] = z_[i];
  }

  // lu_rcond of the whole block (1-norm `norm`): the estimate over these solves, capped
  // by the diagonal blocks' pivots (A^-1's diagonal blocks are theirs' inverses, so
  // sigma_min(A) <= sigma_min(D_k) for every k).
  double rcond(const TriangularPlan &plan, double norm, VectorXd &v, VectorXd &sign,
               VectorXd &old_sign) {
    if (plan.n == 0) return 1.0;
    if (!(norm > 0.0)) return 0.0;
    for (Index j = 0; j < plan.n; ++j)  // a zero or NaN pivot: singular, before any solve
      if (!(std::abs(pivots_[j]) > 0.0)) return 0.0;
    const double inverse = inverse_norm1_estimate(
        plan.n, [&](VectorXd &x) { solve(plan, x); }, [&](VectorXd &x) { solve_transpose(plan, x); },
        v, sign, old_sign);
    const double estimate = inverse == 0.0 ? 0.0 : (1.0 / inverse) / norm;
    return lu_rcond(estimate, plan.n, [&](Index j) { return pivots_[j]; }, norm);
  }

  // Sign of det(A): the diagonal blocks' determinants and the permutations' parity.
  int determinant_sign(const TriangularPlan &plan) const {
    int s = plan.parity;
    for (size_t k = 0; k < f_.size(); ++k) {
      const BandedLU &lu = f_[k].lu;
      if (plan.blocks[k].rows.size() == 1)  // not factorised: its entry
        s *= sign_of(lu.at(0, 0));
      else
        s *= lu.determinant_sign();
    }
    return s;
  }

 private:
  struct Factor {
    BandedLU lu;  // A(rows, cols), at full width
    MatrixXd O;   // A(rows, prior)
    VectorXd t;
  };

  std::vector<Factor> f_;
  VectorXd x_, z_;   // the solves' columns and rows
  VectorXd pivots_;  // u_jj of the blocks' LUs, in block order
  VectorXd colsum_;  // the factorised block's column sums of |a_ij|
};

}  // namespace rsrkit_native
