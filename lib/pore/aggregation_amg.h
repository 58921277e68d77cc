// Smoothed-aggregation algebraic multigrid (AMG) preconditioner for the pore-network pressure
// solve: symmetric positive definite sparse matrices, in particular weighted graph Laplacians
// with extra positive diagonal at rows joined to imposed-pressure (Dirichlet) pores.
//
// Why: conjugate gradients with an incomplete-Cholesky preconditioner needs more iterations the
// larger the network (642 at 60 000 unknowns, 1213 at 615 000); one AMG V-cycle as the
// preconditioner keeps the count nearly independent of the size, so the solve time grows about
// linearly with it.
//
// Method (P. Vanek, J. Mandel, M. Brezina, "Algebraic multigrid by smoothed aggregation for
// second and fourth order elliptic problems", Computing 56 (1996) 179-196), on each level l:
//  1. Strength of connection: j != i is a strong neighbour of i when
//     |a_ij| >= theta_l sqrt(a_ii a_jj) (symmetric in i and j), theta_0 = strength_threshold,
//     halved from level to level as in the paper (theta_l = theta_0 / 2^l). A row without
//     strong neighbours is "isolated" and belongs to no aggregate: its error is left to the
//     smoother, which removes it well (such a row is dominated by its own diagonal).
//  2. Greedy aggregation in the natural row order: (1) a row none of whose strong neighbours is
//     aggregated yet seeds an aggregate of itself and its strong neighbours; (2) every row still
//     left joins the pass-1 aggregate it is most strongly connected to, |a_ij| / sqrt(a_ii a_jj);
//     (3) every row still left seeds an aggregate of itself and its still-free strong neighbours.
//  3. Tentative prolongator: the aggregate indicator (piecewise constant, the near null space of
//     a Laplacian), not normalised (the V-cycle does not depend on the columns' scaling).
//  4. Prolongator smoothing: P = (I - omega D^-1 A_F) P_tent, D = diag(A), A_F = A with its weak
//     off-diagonals dropped and added to the diagonal (row sums kept, so constants stay in the
//     kernel where A has one), omega = 4 / (3 rho), rho ~ rho(D^-1 A_F) from 10 power iterations
//     of the similar symmetric D^-1/2 A_F D^-1/2 from a fixed pseudo-random start vector.
//     Then truncation: in each row of P, entries below 0.3 x the row's largest magnitude are
//     dropped and the rest rescaled to the row's sum (constants stay interpolated). This keeps
//     the coarse stencils from growing: on networks whose conductances span four decades the
//     operator complexity falls from ~2.1 to ~1.7 with the same CG iteration count.
//  5. Galerkin coarse operator A_c = P^T A P, computed as its upper triangle and mirrored, so
//     that it is exactly symmetric.
// Coarsening stops at coarse_size unknowns or less, at max_levels levels, or when every row of a
// level is isolated; that last level is factorised exactly (Eigen::SimplicialLDLT, AMD order).
//
// solve(r) applies one V-cycle from a zero guess: presmooth forward Gauss-Seidel sweeps,
// restrict the residual, recurse, prolongate and add the correction, postsmooth backward
// Gauss-Seidel sweeps. The backward sweep is the A-adjoint of the forward one, so with
// presmooth == postsmooth the V-cycle is a symmetric positive definite operator M^-1, as
// conjugate gradients requires (pb::pore::preconditioned_cg). With a single level (n <=
// coarse_size) solve(r) is the exact solution A^-1 r. The first sweep from zero reads only the
// part of each row left of the diagonal and, with one presmoothing sweep, the residual only the
// part right of it: one pass over the matrix for both.
//
// Contract: A is square, symmetric with both triangles stored (its columns are read as rows),
// positive definite, with positive diagonal; it need not be an M-matrix, but that is the case it
// is tuned for. The method is scale-free: no units enter it. Everything is serial and free of
// randomness: the same matrix gives the same output bit for bit. compute() keeps a copy of A.
//
// Threading: solve() reuses work vectors held in the object, so one object must not serve
// concurrent solve() calls; separate objects are independent. The object is movable, not
// copyable.
#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace pb::pore {

struct AmgOptions {
  double strength_threshold = 0.08;  // theta of the strength test, in [0, 1)
  int coarse_size = 500;             // a level this small (unknowns) or smaller is solved directly
  int max_levels = 20;               // including the finest and the directly solved coarsest
  int presmooth = 1, postsmooth = 1;  // Gauss-Seidel sweeps; equal for a symmetric V-cycle
};

class AggregationAmg {
 public:
  // Throws pb::Error (InvalidArgument) on options outside their ranges.
  explicit AggregationAmg(AmgOptions options = {});
  ~AggregationAmg();
  AggregationAmg(AggregationAmg&&) noexcept;
  AggregationAmg& operator=(AggregationAmg&&) noexcept;
  AggregationAmg(const AggregationAmg&) = delete;
  AggregationAmg& operator=(const AggregationAmg&) = delete;

  // Builds the hierarchy. Throws pb::Error: InvalidArgument for an empty or non-square matrix
  // or one with duplicate entries (a Map of raw arrays),
  // NumericalFailure for a diagonal entry that is not positive and finite (on any level) or a
  // coarsest matrix that is singular or not positive definite. After a throw the object holds no
  // hierarchy (solve() throws until compute() succeeds).
  void compute(const Eigen::SparseMatrix<double>& A);

  // One symmetric V-cycle from a zero guess: z = M^-1 r (exact, A^-1 r, on a single level).
  // Throws pb::Error (InvalidArgument) before compute() or for a vector of the wrong size.
  Eigen::VectorXd solve(const Eigen::VectorXd& r) const;

  int levels() const;                 // including the coarsest; 0 before compute()
  double operator_complexity() const;  // sum over levels of nnz / nnz(A); 0 before compute()

 private:
  struct Level {
    Eigen::SparseMatrix<double> A;     // this level's operator (empty on the coarsest)
    std::vector<Eigen::SparseMatrix<double>::StorageIndex> diagonal;  // position of a_ii in A's storage
    Eigen::VectorXd inv_diag;          // 1 / a_ii, for the smoother
    // Restriction R = P^T (coarse x fine, column-major): column i holds row i of P, so both
    // r_c = R r (scatter) and x += P x_c (gather) run over its columns.
    Eigen::SparseMatrix<double> R;
    mutable Eigen::VectorXd x, b;  // work vectors of solve() (unused on the finest level)
  };

  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  void forward_gauss_seidel_from_zero(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  void forward_gauss_seidel(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  void backward_gauss_seidel(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  void restrict_residual(const Level& l, const Eigen::VectorXd& b, const Eigen::VectorXd& x, bool after_one_sweep,
                         Eigen::VectorXd& coarse_b) const;
  void prolongate_add(const Level& l, const Eigen::VectorXd& coarse_x, Eigen::VectorXd& x) const;

  AmgOptions options_;
  std::vector<Level> levels_;  // finest first; the last one is solved by coarse_
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> coarse_;
  std::vector<long long> nnz_;  // nonzeros per level, for operator_complexity()
};

}  // namespace pb::pore
