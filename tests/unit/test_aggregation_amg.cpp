// Smoothed-aggregation AMG preconditioner of the pore-network pressure solve
// (lib/pore/aggregation_amg.h).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "pore/aggregation_amg.h"
#include "pore/preconditioned_cg.h"
#include "util/error.h"

namespace pb::pore {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using IncompleteCholeskyPreconditioner = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>;

// Uniform in [0, 1) from the generator's integer output (std::mt19937_64's sequence is fixed
// by the standard; std::uniform_real_distribution's mapping is not).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Conductance log-uniform over `decades` decades: 10^(decades u).
double log_uniform(std::mt19937_64& rng, double decades) { return std::pow(10.0, decades * uniform01(rng)); }

struct LinearSystem {
  SpMat A;
  Eigen::VectorXd b;
};

// Assembles the network Laplacian: an edge between two unknowns adds the usual 2 x 2 block, an
// edge from an unknown to an imposed pressure adds to that unknown's diagonal and right-hand side.
class Assembler {
 public:
  explicit Assembler(Eigen::Index unknowns) : b_(Eigen::VectorXd::Zero(unknowns)), n_(unknowns) {}
  // u, v: unknown index or -1; pu, pv: the imposed pressure where the index is -1.
  void edge(Eigen::Index u, Eigen::Index v, double g, double pu, double pv) {
    if (u >= 0) t_.emplace_back(u, u, g);
    if (v >= 0) t_.emplace_back(v, v, g);
    if (u >= 0 && v >= 0) {
      t_.emplace_back(u, v, -g);
      t_.emplace_back(v, u, -g);
    } else if (u >= 0) {
      b_[u] += g * pv;
    } else if (v >= 0) {
      b_[v] += g * pu;
    }
  }
  LinearSystem finish() {
    LinearSystem s;
    s.A.resize(n_, n_);
    s.A.setFromTriplets(t_.begin(), t_.end());
    s.b = b_;
    return s;
  }

 private:
  std::vector<Eigen::Triplet<double>> t_;
  Eigen::VectorXd b_;
  Eigen::Index n_;
};

// 7-point graph Laplacian on n^3 nodes, conductances log-uniform over `decades`; the x = 0 face
// is held at pressure 1 and the x = n-1 face at 0, so the unknowns are the (n-2) n^2 others.
LinearSystem lattice(int n, double decades = 4, std::uint64_t seed = 42) {
  auto unknown = [n](int x, int y, int z) -> Eigen::Index {
    if (x == 0 || x == n - 1) return -1;
    return (static_cast<Eigen::Index>(z) * n + y) * (n - 2) + (x - 1);
  };
  auto pressure = [n](int x) { return x == 0 ? 1.0 : x == n - 1 ? 0.0 : 0.5; };
  std::mt19937_64 rng(seed);
  Assembler a(static_cast<Eigen::Index>(n - 2) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int step[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (const auto& d : step) {
          const int x2 = x + d[0], y2 = y + d[1], z2 = z + d[2];
          if (x2 >= n || y2 >= n || z2 >= n) continue;
          const double g = log_uniform(rng, decades);  // drawn for every edge: same field for any faces
          const Eigen::Index u = unknown(x, y, z), v = unknown(x2, y2, z2);
          if (u < 0 && v < 0) continue;
          a.edge(u, v, g, pressure(x), pressure(x2));
        }
      }
  return a.finish();
}

// Unstructured network: `points` random points in the unit cube, each joined to its `k` nearest
// neighbours (brute force), conductances log-uniform over `decades`; pressure 1 at points with
// x < 0.05 and 0 at x > 0.95. Only points connected to an imposed pressure are unknowns.
LinearSystem nearest_neighbour_network(int points, int k, double decades, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(points));
  for (auto& q : p) q = Eigen::Vector3d(uniform01(rng), uniform01(rng), uniform01(rng));
  std::vector<std::pair<int, int>> edges;
  std::vector<std::pair<double, int>> d(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    for (int j = 0; j < points; ++j) d[static_cast<std::size_t>(j)] = {(p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(j)]).squaredNorm(), j};
    std::partial_sort(d.begin(), d.begin() + k + 1, d.end());
    for (int m = 1; m <= k; ++m) edges.emplace_back(std::min(i, d[static_cast<std::size_t>(m)].second), std::max(i, d[static_cast<std::size_t>(m)].second));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> imposed(static_cast<std::size_t>(points), -1);  // -1: free
  for (int i = 0; i < points; ++i) {
    const double x = p[static_cast<std::size_t>(i)].x();
    if (x < 0.05) imposed[static_cast<std::size_t>(i)] = 1;
    if (x > 0.95) imposed[static_cast<std::size_t>(i)] = 0;
  }
  // Free points reachable from an imposed one (the others would make A singular).
  std::vector<std::vector<int>> adjacency(static_cast<std::size_t>(points));
  for (const auto& [i, j] : edges) {
    adjacency[static_cast<std::size_t>(i)].push_back(j);
    adjacency[static_cast<std::size_t>(j)].push_back(i);
  }
  std::vector<char> reached(static_cast<std::size_t>(points), 0);
  std::vector<int> stack;
  for (int i = 0; i < points; ++i)
    if (imposed[static_cast<std::size_t>(i)] >= 0) {
      reached[static_cast<std::size_t>(i)] = 1;
      stack.push_back(i);
    }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int j : adjacency[static_cast<std::size_t>(i)])
      if (!reached[static_cast<std::size_t>(j)] && imposed[static_cast<std::size_t>(j)] < 0) {
        reached[static_cast<std::size_t>(j)] = 1;
        stack.push_back(j);
      }
  }
  std::vector<Eigen::Index> unknown(static_cast<std::size_t>(points), -1);
  Eigen::Index m = 0;
  for (int i = 0; i < points; ++i)
    if (reached[static_cast<std::size_t>(i)] && imposed[static_cast<std::size_t>(i)] < 0) unknown[static_cast<std::size_t>(i)] = m++;
  Assembler a(m);
  for (const auto& [i, j] : edges) {
    const double g = log_uniform(rng, decades);
    const Eigen::Index u = unknown[static_cast<std::size_t>(i)], v = unknown[static_cast<std::size_t>(j)];
    if (u < 0 && v < 0) continue;
    a.edge(u, v, g, imposed[static_cast<std::size_t>(i)], imposed[static_cast<std::size_t>(j)]);
  }
  return a.finish();
}

Eigen::VectorXd random_vector(Eigen::Index n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = 2 * uniform01(rng) - 1;
  return v;
}

template <class Preconditioner>
CgOutcome solve_cg(const SpMat& A, const Preconditioner& m, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   double tolerance) {
  x = Eigen::VectorXd::Zero(b.size());
  return preconditioned_cg(A, m, b, x, tolerance, 100000, 1 << 30, [](std::int64_t, double) {});
}

double relative_residual(const SpMat& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  return (b - A * x).norm() / b.norm();
}

// M^-1 as a dense matrix, column by column.
Eigen::MatrixXd dense_inverse(const AggregationAmg& amg, Eigen::Index n) {
  Eigen::MatrixXd M(n, n);
  for (Eigen::Index k = 0; k < n; ++k) M.col(k) = amg.solve(Eigen::VectorXd::Unit(n, k));
  return M;
}

TEST(AggregationAmg, LatticeIterationsDoNotGrowWithSize) {
  std::int64_t amg_iterations[2] = {0, 0};
  const int sizes[2] = {16, 48};
  for (int s = 0; s < 2; ++s) {
    const LinearSystem sys = lattice(sizes[s]);
    AggregationAmg amg;
    amg.compute(sys.A);
    EXPECT_GE(amg.levels(), 2);
    // Four decades of conductance leave ~2 strong neighbours per row, so the finest aggregates
    // are small (~3.5 rows) and the complexity is ~1.85 (2.2-2.5 without prolongator truncation).
    EXPECT_LT(amg.operator_complexity(), 2.0);
    Eigen::VectorXd x;
    const CgOutcome cg = solve_cg(sys.A, amg, sys.b, x, 1e-8);
    ASSERT_TRUE(cg.converged) << "n = " << sizes[s];
    EXPECT_LE(relative_residual(sys.A, sys.b, x), 1e-8 * 1.01);
    amg_iterations[s] = cg.iterations;

    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, IncompleteCholeskyPreconditioner> reference;
    reference.setTolerance(1e-12);
    reference.setMaxIterations(100000);
    reference.compute(sys.A);
    const Eigen::VectorXd x_ref = reference.solve(sys.b);
    ASSERT_EQ(reference.info(), Eigen::Success);
    EXPECT_LE((x - x_ref).norm(), 1e-6 * x_ref.norm()) << "n = " << sizes[s];

    if (s == 1) {  // the same CG iteration and stopping test with incomplete Cholesky
      IncompleteCholeskyPreconditioner ic;
      ic.compute(sys.A);
      Eigen::VectorXd x_ic;
      const CgOutcome ic_cg = solve_cg(sys.A, ic, sys.b, x_ic, 1e-8);
      ASSERT_TRUE(ic_cg.converged);
      EXPECT_LE(10 * cg.iterations, ic_cg.iterations) << "AMG " << cg.iterations << ", IC " << ic_cg.iterations;
    }
  }
  // Size independence: 27 times the unknowns, about the same iteration count.
  EXPECT_LE(amg_iterations[1], 1.5 * amg_iterations[0] + 2) << amg_iterations[0] << " -> " << amg_iterations[1];
}

TEST(AggregationAmg, VCycleIsSymmetricPositiveDefinite) {
  const LinearSystem sys = lattice(12, 4, 7);
  for (const int sweeps : {1, 2}) {
    AmgOptions o;
    o.coarse_size = 20;  // several levels on a small matrix
    o.presmooth = o.postsmooth = sweeps;
    AggregationAmg amg(o);
    amg.compute(sys.A);
    ASSERT_GE(amg.levels(), 3);
    const Eigen::Index n = sys.A.rows();
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Eigen::VectorXd x = random_vector(n, 2 * seed), y = random_vector(n, 2 * seed + 1);
      const Eigen::VectorXd Mx = amg.solve(x), My = amg.solve(y);
      const double yMx = y.dot(Mx), xMy = x.dot(My);
      EXPECT_LE(std::abs(yMx - xMy), 1e-10 * y.norm() * Mx.norm()) << yMx << " vs " << xMy;
      EXPECT_GT(x.dot(Mx), 0);
    }
    // Positive also on the smoothest and the most oscillatory vector.
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
    EXPECT_GT(ones.dot(amg.solve(ones)), 0);
    Eigen::VectorXd alternating(n);
    for (Eigen::Index i = 0; i < n; ++i) alternating[i] = i % 2 ? -1 : 1;
    EXPECT_GT(alternating.dot(amg.solve(alternating)), 0);
  }
}

TEST(AggregationAmg, TinySystemsAreSolvedExactly) {
  {
    SpMat A(1, 1);
    A.insert(0, 0) = 4;
    AggregationAmg amg;
    amg.compute(A);
    EXPECT_EQ(amg.levels(), 1);
    EXPECT_DOUBLE_EQ(amg.operator_complexity(), 1.0);
    EXPECT_NEAR(amg.solve(Eigen::VectorXd::Constant(1, 2.0))[0], 0.5, 1e-15);
  }
  {
    Eigen::Matrix2d dense;
    dense << 2, -1, -1, 3;
    const SpMat A = dense.sparseView();
    AggregationAmg amg;
    amg.compute(A);
    EXPECT_LE((dense_inverse(amg, 2) - dense.inverse()).cwiseAbs().maxCoeff(), 1e-12 * dense.inverse().cwiseAbs().maxCoeff());
  }
  {
    const LinearSystem sys = lattice(6);  // 144 unknowns < coarse_size = 500
    AggregationAmg amg;
    amg.compute(sys.A);
    EXPECT_EQ(amg.levels(), 1);
    const Eigen::MatrixXd dense = Eigen::MatrixXd(sys.A);
    const Eigen::MatrixXd inverse = dense.ldlt().solve(Eigen::MatrixXd::Identity(dense.rows(), dense.cols()));
    EXPECT_LE((dense_inverse(amg, dense.rows()) - inverse).cwiseAbs().maxCoeff(), 1e-12 * inverse.cwiseAbs().maxCoeff());
  }
  {
    // Forced to coarsen a 2 x 2 system (coarse_size 1): a two-level V-cycle, not exact, but
    // still a working preconditioner.
    Eigen::Matrix2d dense;
    dense << 2, -1, -1, 3;
    const SpMat A = dense.sparseView();
    AmgOptions o;
    o.coarse_size = 1;
    AggregationAmg amg(o);
    amg.compute(A);
    EXPECT_EQ(amg.levels(), 2);
    const Eigen::VectorXd b(Eigen::Vector2d(1, 2));
    Eigen::VectorXd x;
    const CgOutcome cg = solve_cg(A, amg, b, x, 1e-12);
    EXPECT_TRUE(cg.converged);
    EXPECT_LE(cg.iterations, 2);
    EXPECT_LE((x - dense.inverse() * b).norm(), 1e-12);
  }
}

TEST(AggregationAmg, SameMatrixGivesBitwiseSameOutput) {
  const LinearSystem sys = lattice(20, 4, 3);
  AmgOptions o;
  o.coarse_size = 50;
  AggregationAmg first(o), second(o);
  first.compute(sys.A);
  second.compute(sys.A);
  ASSERT_GE(first.levels(), 3);
  ASSERT_EQ(first.levels(), second.levels());
  const Eigen::VectorXd r = random_vector(sys.A.rows(), 11);
  const Eigen::VectorXd z1 = first.solve(r), z2 = second.solve(r);
  EXPECT_EQ(std::memcmp(z1.data(), z2.data(), sizeof(double) * static_cast<std::size_t>(z1.size())), 0);
  // Reusing the work vectors does not change anything either.
  first.solve(random_vector(sys.A.rows(), 12));
  const Eigen::VectorXd z3 = first.solve(r);
  EXPECT_EQ(std::memcmp(z1.data(), z3.data(), sizeof(double) * static_cast<std::size_t>(z1.size())), 0);
  // Nor does the whole solve.
  Eigen::VectorXd x1, x2;
  solve_cg(sys.A, first, sys.b, x1, 1e-8);
  solve_cg(sys.A, second, sys.b, x2, 1e-8);
  EXPECT_EQ(std::memcmp(x1.data(), x2.data(), sizeof(double) * static_cast<std::size_t>(x1.size())), 0);
}

void expect_numerical_failure(const SpMat& A, const AmgOptions& o = {}) {
  AggregationAmg amg(o);
  try {
    amg.compute(A);
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NumericalFailure) << e.what();
  }
  EXPECT_THROW(amg.solve(Eigen::VectorXd::Zero(A.rows())), Error);  // no hierarchy after a failure
}

TEST(AggregationAmg, BadDiagonalOrSingularCoarseMatrixThrows) {
  const LinearSystem sys = lattice(10);
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    SpMat A = sys.A;
    A.coeffRef(37, 37) = bad;
    expect_numerical_failure(A);  // 800 unknowns: caught before any coarsening
    SpMat small(2, 2);
    small.insert(0, 0) = 1;
    small.insert(1, 1) = bad;
    expect_numerical_failure(small);
  }
  {
    SpMat missing(2, 2);  // no diagonal entry stored in row 1
    missing.insert(0, 0) = 1;
    missing.insert(0, 1) = 0.5;
    missing.insert(1, 0) = 0.5;
    expect_numerical_failure(missing);
  }
  Eigen::Matrix2d singular, indefinite;
  singular << 1, 1, 1, 1;
  indefinite << 1, 2, 2, 1;
  expect_numerical_failure(singular.sparseView());
  expect_numerical_failure(indefinite.sparseView());
}

void expect_invalid_argument(const std::function<void()>& f) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
  }
}

TEST(AggregationAmg, MisuseIsReported) {
  expect_invalid_argument([] { AggregationAmg amg(AmgOptions{0.08, 0}); });          // coarse_size 0
  expect_invalid_argument([] { AggregationAmg amg(AmgOptions{1.0}); });              // theta outside [0, 1)
  expect_invalid_argument([] { AggregationAmg amg(AmgOptions{0.08, 500, 20, 0, 0}); });  // no smoothing
  AggregationAmg amg;
  expect_invalid_argument([&] { amg.solve(Eigen::VectorXd::Ones(3)); });  // before compute()
  expect_invalid_argument([&] { amg.compute(SpMat(3, 2)); });
  const LinearSystem sys = lattice(6);
  amg.compute(sys.A);
  expect_invalid_argument([&] { amg.solve(Eigen::VectorXd::Ones(3)); });  // wrong size
}

TEST(AggregationAmg, UnstructuredNetworkConverges) {
  const LinearSystem sys = nearest_neighbour_network(5000, 6, 6, 2024);
  ASSERT_GT(sys.A.rows(), 4000);
  Eigen::SimplicialLDLT<SpMat> direct(sys.A);
  const Eigen::VectorXd x_ref = direct.solve(sys.b);
  for (const int coarse_size : {500, 20}) {
    AmgOptions o;
    o.coarse_size = coarse_size;
    AggregationAmg amg(o);
    amg.compute(sys.A);
    EXPECT_GE(amg.levels(), coarse_size == 500 ? 2 : 3);
    Eigen::VectorXd x;
    const CgOutcome cg = solve_cg(sys.A, amg, sys.b, x, 1e-8);
    EXPECT_TRUE(cg.converged);
    EXPECT_LE(cg.iterations, 40) << "coarse_size " << coarse_size;
    EXPECT_LE(relative_residual(sys.A, sys.b, x), 1e-8 * 1.01);
    EXPECT_LE((x - x_ref).norm(), 1e-5 * x_ref.norm());
  }
}

}  // namespace
}  // namespace pb::pore
