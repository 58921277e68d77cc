// Preconditioned conjugate gradients that can be interrupted: the iteration of Eigen's
// ConjugateGradient (Eigen/src/IterativeLinearSolvers/ConjugateGradient.h, the same operations
// in the same order, so the same iterates bit for bit), with a callback every `poll_every`
// iterations - poll(iterations, relative residual) - that may throw to cancel. Eigen's solver runs its loop to the end, and the pressure
// solve is most of a permeability run, so a cancel request would otherwise wait for it.
// Include after EIGEN_DONT_PARALLELIZE where that is wanted (see network_solve.cpp).
#pragma once

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pb::pore {

struct CgOutcome {
  std::int64_t iterations = 0;  // updates of x; Eigen's count, plus the converging update that
                                // Eigen leaves uncounted (an exact preconditioner gives 1, not 0)
  double relative_residual = 0;  // |b - A x| / |b|
  bool converged = false;
};

// Solves A x = b for symmetric positive definite A (all of it stored), starting from x.
template <class Preconditioner, class Poll>
CgOutcome preconditioned_cg(const Eigen::SparseMatrix<double>& A, const Preconditioner& precond,
                            const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                            std::int64_t max_iterations, std::int64_t poll_every, Poll&& poll) {
  CgOutcome out;
  const double rhs_norm2 = b.squaredNorm();
  if (rhs_norm2 == 0) {
    x.setZero();
    out.converged = true;
    return out;
  }
  const double threshold = std::max(tolerance * tolerance * rhs_norm2, std::numeric_limits<double>::min());
  Eigen::VectorXd residual = b - A * x;
  double residual_norm2 = residual.squaredNorm();
  if (residual_norm2 < threshold) {
    out.relative_residual = std::sqrt(residual_norm2 / rhs_norm2);
    out.converged = true;
    return out;
  }
  Eigen::VectorXd p = precond.solve(residual), z(b.size()), tmp(b.size());
  double abs_new = residual.dot(p);
  std::int64_t i = 0;
  while (i < max_iterations) {
    tmp.noalias() = A * p;
    const double alpha = abs_new / p.dot(tmp);
    x += alpha * p;
    residual -= alpha * tmp;
    residual_norm2 = residual.squaredNorm();
    if (residual_norm2 < threshold) {
      out.converged = true;
      ++i;
      break;
    }
    z = precond.solve(residual);
    const double abs_old = abs_new;
    abs_new = residual.dot(z);
    p = z + (abs_new / abs_old) * p;
    ++i;
    if (i % poll_every == 0) poll(i, std::sqrt(residual_norm2 / rhs_norm2));
  }
  out.iterations = i;
  out.relative_residual = std::sqrt(residual_norm2 / rhs_norm2);
  return out;
}

}  // namespace pb::pore
