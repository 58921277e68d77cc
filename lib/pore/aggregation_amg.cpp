// Smoothed-aggregation AMG (see the header for the method and its references).
// Nothing here uses Eigen's OpenMP kernels: the transposes and the simplicial factorisation are
// serial, and the setup products, the smoother and the transfers are hand-written loops, so the
// hierarchy and every V-cycle are deterministic.
#include "pore/aggregation_amg.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "util/check.h"
#include "util/error.h"
#include "util/random.h"

namespace pb::pore {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using StorageIndex = SpMat::StorageIndex;

// Power iterations for rho(D^-1 A_F). The estimate only sets omega; from 10 to 40 iterations the
// CG iteration count on the pore networks tried changes by at most one.
constexpr int kPowerIterations = 10;
// Prolongator truncation: entries of a row of P below this fraction of the row's largest are
// dropped and the rest rescaled to the row's sum (constants stay interpolated). On pore networks
// whose conductances span four decades it brings the operator complexity from ~2.1 to ~1.7 for
// the same CG iteration count (+-1): the coarse stencils grow far less.
constexpr double kTruncation = 0.3;
// The strength threshold halves from one level to the next (Vanek, Mandel, Brezina 1996,
// section 4: eps_l = 0.08 (1/2)^(l-1)): Galerkin coarse operators have wider, flatter stencils,
// and a fixed threshold would leave many of their rows without strong neighbours.
constexpr double kThresholdFactorPerLevel = 0.5;
constexpr int kFree = -1;      // aggregation state: not yet in an aggregate
constexpr int kIsolated = -2;  // no strong neighbour: in no aggregate, left to the smoother

std::string level_name(std::size_t level) { return "aggregation AMG: level " + std::to_string(level); }

// Builds a compressed column-major matrix column by column, without an intermediate copy.
class ColumnBuilder {
 public:
  ColumnBuilder(Eigen::Index rows, Eigen::Index cols, Eigen::Index expected_nonzeros) {
    m_.resize(rows, cols);
    m_.data().reserve(expected_nonzeros);
  }
  void push(StorageIndex row, double value) { m_.data().append(value, row); }
  void end_column(Eigen::Index col) { m_.outerIndexPtr()[col + 1] = static_cast<StorageIndex>(m_.data().size()); }
  // Eigen 3.4's SparseMatrix has no move constructor: swap out, and return by NRVO.
  SpMat finish() {
    SpMat out;
    out.swap(m_);
    return out;
  }

 private:
  SpMat m_;
};

// Dense accumulator for one sparse column (or row): values by index plus the touched indices.
class SparseAccumulator {
 public:
  explicit SparseAccumulator(Eigen::Index size) : value_(static_cast<std::size_t>(size), 0.0), used_(static_cast<std::size_t>(size), 0) {}
  void add(StorageIndex index, double v) {
    if (!used_[static_cast<std::size_t>(index)]) {
      used_[static_cast<std::size_t>(index)] = 1;
      touched_.push_back(index);
    }
    value_[static_cast<std::size_t>(index)] += v;
  }
  // The touched indices in ascending order (Eigen's compressed format wants sorted indices).
  const std::vector<StorageIndex>& sorted_indices() {
    std::sort(touched_.begin(), touched_.end());
    return touched_;
  }
  double operator[](StorageIndex index) const { return value_[static_cast<std::size_t>(index)]; }
  void clear() {
    for (StorageIndex index : touched_) {
      value_[static_cast<std::size_t>(index)] = 0;
      used_[static_cast<std::size_t>(index)] = 0;
    }
    touched_.clear();
  }

 private:
  std::vector<double> value_;
  std::vector<char> used_;
  std::vector<StorageIndex> touched_;
};

bool strictly_sorted_columns(const SpMat& M) {
  for (Eigen::Index j = 0; j < M.outerSize(); ++j)
    for (StorageIndex k = M.outerIndexPtr()[j] + 1; k < M.outerIndexPtr()[j + 1]; ++k)
      if (M.innerIndexPtr()[k - 1] >= M.innerIndexPtr()[k]) return false;
  return true;
}

// A compressed copy with strictly increasing indices in every column (the smoother splits each
// column at its diagonal). Eigen's own operations keep them so; a transpose sorts a matrix
// mapped from unsorted arrays; duplicate entries are refused.
SpMat compressed_sorted(const SpMat& A) {
  SpMat M = A;
  M.makeCompressed();
  if (strictly_sorted_columns(M)) return M;
  const SpMat T = M.transpose();
  M = T.transpose();
  if (!strictly_sorted_columns(M))
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: the matrix has duplicate entries");
  return M;
}

// Position of each column's diagonal entry, checked positive and finite: the smoother divides by
// it and the strength test takes its square root.
std::vector<StorageIndex> checked_diagonal_positions(const SpMat& A, std::size_t level) {
  std::vector<StorageIndex> position(static_cast<std::size_t>(A.cols()), -1);
  for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
    for (StorageIndex k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k)
      if (A.innerIndexPtr()[k] == i) position[static_cast<std::size_t>(i)] = k;
    const StorageIndex k = position[static_cast<std::size_t>(i)];
    const double d = k >= 0 ? A.valuePtr()[k] : 0.0;
    if (!(d > 0) || !std::isfinite(d))
      throw Error(ErrorKind::NumericalFailure, level_name(level) + ": diagonal entry " + std::to_string(i) + " is " +
                                                   format_number(d) +
                                                   "; the matrix must be positive definite (positive diagonal)");
  }
  return position;
}

Eigen::VectorXd diagonal_values(const SpMat& A, const std::vector<StorageIndex>& position) {
  Eigen::VectorXd d(A.cols());
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = A.valuePtr()[position[static_cast<std::size_t>(i)]];
  return d;
}

// strong[k] for the k-th stored entry: an off-diagonal with |a_ij| >= theta sqrt(a_ii a_jj).
// Symmetric in i and j (for a symmetric A), so the columns can be read as rows.
std::vector<char> strong_connections(const SpMat& A, const Eigen::VectorXd& sqrt_diag, double theta) {
  std::vector<char> strong(static_cast<std::size_t>(A.nonZeros()), 0);
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (Eigen::Index i = 0; i < A.outerSize(); ++i)
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) {
      const StorageIndex j = inner[k];
      strong[static_cast<std::size_t>(k)] =
          j != i && value[k] != 0 && std::abs(value[k]) >= theta * (sqrt_diag[i] * sqrt_diag[j]);
    }
  return strong;
}

struct Aggregates {
  std::vector<int> of;  // aggregate of each row, or kIsolated
  int count = 0;
};

void mark_isolated(const SpMat& A, const std::vector<char>& strong, std::vector<int>& of) {
  for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
    bool any = false;
    for (StorageIndex k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1] && !any; ++k)
      any = strong[static_cast<std::size_t>(k)];
    if (!any) of[static_cast<std::size_t>(i)] = kIsolated;
  }
}

// Pass 1: a row whose strong neighbours are all still free seeds an aggregate of itself and
// them; these disjoint neighbourhoods are the backbone of the coarse space.
void seed_free_neighbourhoods(const SpMat& A, const std::vector<char>& strong, Aggregates& a) {
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
    if (a.of[static_cast<std::size_t>(i)] != kFree) continue;
    bool neighbourhood_free = true;
    for (StorageIndex k = outer[i]; k < outer[i + 1] && neighbourhood_free; ++k)
      neighbourhood_free = !strong[static_cast<std::size_t>(k)] || a.of[static_cast<std::size_t>(inner[k])] < 0;
    if (!neighbourhood_free) continue;
    a.of[static_cast<std::size_t>(i)] = a.count;
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k)
      if (strong[static_cast<std::size_t>(k)]) a.of[static_cast<std::size_t>(inner[k])] = a.count;
    ++a.count;
  }
}

// Pass 2: a row left over joins the pass-1 aggregate it is most strongly coupled to,
// |a_ij| / sqrt(a_ii a_jj) (the first such in row order on a tie). The joins are applied after
// the pass, so that a row joins through a pass-1 member only and aggregates do not grow chains.
void join_strongest_neighbour(const SpMat& A, const std::vector<char>& strong, const Eigen::VectorXd& sqrt_diag,
                              Aggregates& a) {
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  std::vector<std::pair<Eigen::Index, int>> joins;
  for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
    if (a.of[static_cast<std::size_t>(i)] != kFree) continue;
    int best = -1;
    double best_strength = -1;
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) {
      const int target = a.of[static_cast<std::size_t>(inner[k])];
      if (!strong[static_cast<std::size_t>(k)] || target < 0) continue;
      const double s = std::abs(value[k]) / (sqrt_diag[i] * sqrt_diag[inner[k]]);
      if (s > best_strength) {
        best_strength = s;
        best = target;
      }
    }
    if (best >= 0) joins.emplace_back(i, best);
  }
  for (const auto& [i, target] : joins) a.of[static_cast<std::size_t>(i)] = target;
}

// Pass 3: a row still free (its strong neighbours were all taken by pass-2 joins) seeds an
// aggregate with its still-free strong neighbours.
void aggregate_remaining(const SpMat& A, const std::vector<char>& strong, Aggregates& a) {
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  for (Eigen::Index i = 0; i < A.outerSize(); ++i) {
    if (a.of[static_cast<std::size_t>(i)] != kFree) continue;
    a.of[static_cast<std::size_t>(i)] = a.count;
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k)
      if (strong[static_cast<std::size_t>(k)] && a.of[static_cast<std::size_t>(inner[k])] == kFree)
        a.of[static_cast<std::size_t>(inner[k])] = a.count;
    ++a.count;
  }
}

// Greedy aggregation in the natural row order (Vanek, Mandel, Brezina 1996, section 3).
Aggregates aggregate(const SpMat& A, const std::vector<char>& strong, const Eigen::VectorXd& sqrt_diag) {
  Aggregates a;
  a.of.assign(static_cast<std::size_t>(A.rows()), kFree);
  mark_isolated(A, strong, a.of);
  seed_free_neighbourhoods(A, strong, a);
  join_strongest_neighbour(A, strong, sqrt_diag, a);
  aggregate_remaining(A, strong, a);
  return a;
}

// The filtered matrix A_F: A's strong off-diagonals, with the weak ones added to the diagonal so
// that A_F has A's row sums. Its diagonal; the off-diagonals are A's entries flagged strong.
// Takes A's diagonal and turns it into A_F's, in place.
Eigen::VectorXd filtered_diagonal(const SpMat& A, const std::vector<char>& strong, Eigen::VectorXd d) {
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (Eigen::Index i = 0; i < A.outerSize(); ++i)
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k)
      if (inner[k] != i && !strong[static_cast<std::size_t>(k)]) d[i] += value[k];
  return d;
}

// rho(D^-1 A_F): the largest eigenvalue of the similar symmetric B = S A_F S, S = D^-1/2, by
// power iteration (Rayleigh quotient) from a fixed pseudo-random start - deterministic, and
// unlike a constant it has a component along the top (oscillatory) eigenvector. The strong flags
// multiply the off-diagonals instead of branching on them. Falls back to 2 (the Gershgorin
// bound of a diagonally dominant A) if the estimate is not usable.
double spectral_radius(const SpMat& A, const std::vector<char>& strong, const Eigen::VectorXd& filtered_diag,
                       const Eigen::VectorXd& sqrt_diag) {
  const Eigen::Index n = A.rows();
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const char* is_strong = strong.data();
  Random random(0x5EEDA3C0FFEEULL);
  Eigen::VectorXd v(n), w(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = random.uniform(-1, 1);
  v /= v.norm();
  double rho = 0;
  for (int it = 0; it < kPowerIterations; ++it) {
    w = v.cwiseQuotient(sqrt_diag);  // S v
    double rayleigh = 0, norm2 = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      double s = filtered_diag[i] * w[i];
      for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) s += static_cast<double>(is_strong[k]) * value[k] * w[inner[k]];
      s /= sqrt_diag[i];  // (S A_F S v)_i
      rayleigh += v[i] * s;
      norm2 += s * s;
      y[i] = s;
    }
    rho = rayleigh;
    if (!(norm2 > 0)) break;
    v = y / std::sqrt(norm2);
  }
  return rho > 0 && std::isfinite(rho) ? rho : 2.0;
}

// Row i of the smoothed prolongator P = (I - omega D^-1 A_F) P_tent, P_tent the (unnormalised)
// aggregate indicator, accumulated per coarse column; then truncated (see kTruncation).
void smoothed_prolongator_row(const SpMat& A, const std::vector<char>& strong, const Aggregates& a,
                              const Eigen::VectorXd& filtered_diag, double scale, Eigen::Index i,
                              SparseAccumulator& row) {
  const int own = a.of[static_cast<std::size_t>(i)];
  if (own >= 0) row.add(own, 1.0 - scale * filtered_diag[i]);
  for (StorageIndex k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
    const int g = a.of[static_cast<std::size_t>(A.innerIndexPtr()[k])];
    if (strong[static_cast<std::size_t>(k)] && g >= 0) row.add(g, -scale * A.valuePtr()[k]);
  }
}

// R = P^T (coarse x fine, column-major: column i is row i of P), built row by row of P.
SpMat smoothed_restriction(const SpMat& A, const std::vector<char>& strong, const Aggregates& a,
                           const Eigen::VectorXd& inv_diag, const Eigen::VectorXd& filtered_diag, double omega,
                           double truncation) {
  const Eigen::Index n = A.rows();
  ColumnBuilder R(a.count, n, A.nonZeros());
  SparseAccumulator row(a.count);
  for (Eigen::Index i = 0; i < n; ++i) {
    smoothed_prolongator_row(A, strong, a, filtered_diag, omega * inv_diag[i], i, row);
    const std::vector<StorageIndex>& columns = row.sorted_indices();
    double largest = 0, sum = 0, kept_sum = 0;
    for (StorageIndex g : columns) {
      largest = std::max(largest, std::abs(row[g]));
      sum += row[g];
    }
    const double cut = truncation * largest;
    for (StorageIndex g : columns)
      if (std::abs(row[g]) >= cut) kept_sum += row[g];
    // Rescale to the row sum unless that would flip or blow up the kept entries (rows with
    // cancelling signs, which occur on coarse levels).
    const double ratio = kept_sum != 0 ? sum / kept_sum : 0.0;
    const double rescale = ratio > 0.5 && ratio < 2 ? ratio : 1.0;
    for (StorageIndex g : columns)
      if (std::abs(row[g]) >= cut) R.push(g, row[g] * rescale);
    R.end_column(i);
    row.clear();
  }
  return R.finish();
}

// Upper triangle (rows J <= I of column I) of A_c = P^T A P = R A R^T: column I sums
// p_iI a_ki p_kJ over the fine rows i of coarse column I, their neighbours k and the coarse
// columns J of row k of P. One triangle, mirrored, makes A_c exactly symmetric (the smoother
// reads its columns as rows) for half the work.
SpMat galerkin_upper(const SpMat& A, const SpMat& R, const SpMat& P) {
  const Eigen::Index nc = R.rows();
  const StorageIndex *a_outer = A.outerIndexPtr(), *a_inner = A.innerIndexPtr();
  const double* a_value = A.valuePtr();
  const StorageIndex *r_outer = R.outerIndexPtr(), *r_inner = R.innerIndexPtr();
  const double* r_value = R.valuePtr();
  const StorageIndex *p_outer = P.outerIndexPtr(), *p_inner = P.innerIndexPtr();
  const double* p_value = P.valuePtr();
  // A generous estimate of nnz(U): reserved but untouched memory costs no pages.
  const double width = static_cast<double>(R.nonZeros()) / static_cast<double>(std::max<Eigen::Index>(1, R.cols()));
  ColumnBuilder U(nc, nc, static_cast<Eigen::Index>(static_cast<double>(A.nonZeros()) * width * width / 2));
  SparseAccumulator column(nc);
  for (Eigen::Index I = 0; I < nc; ++I) {
    for (StorageIndex m = p_outer[I]; m < p_outer[I + 1]; ++m) {
      const StorageIndex i = p_inner[m];
      for (StorageIndex q = a_outer[i]; q < a_outer[i + 1]; ++q) {
        const StorageIndex k = a_inner[q];
        const double v = p_value[m] * a_value[q];
        for (StorageIndex t = r_outer[k]; t < r_outer[k + 1] && r_inner[t] <= I; ++t) column.add(r_inner[t], v * r_value[t]);
      }
    }
    for (StorageIndex J : column.sorted_indices()) U.push(J, column[J]);
    U.end_column(I);
    column.clear();
  }
  return U.finish();
}

// The full symmetric matrix from its upper triangle U, in one pass and one allocation: column I
// holds column I of U (rows <= I), then the entries U(I, J) of row I right of the diagonal, which
// arrive in ascending J when U's columns are walked in order.
SpMat mirror_upper(const SpMat& U) {
  const Eigen::Index n = U.cols();
  const StorageIndex* u_outer = U.outerIndexPtr();
  const StorageIndex* u_inner = U.innerIndexPtr();
  const double* u_value = U.valuePtr();
  SpMat full(n, n);
  StorageIndex* outer = full.outerIndexPtr();
  for (Eigen::Index J = 0; J < n; ++J) {
    outer[J + 1] += u_outer[J + 1] - u_outer[J];  // column J of U
    for (StorageIndex t = u_outer[J]; t < u_outer[J + 1]; ++t)
      if (u_inner[t] < J) ++outer[u_inner[t] + 1];  // its mirror, in column u_inner[t]
  }
  for (Eigen::Index J = 0; J < n; ++J) outer[J + 1] += outer[J];
  full.resizeNonZeros(outer[n]);
  StorageIndex* inner = full.innerIndexPtr();
  double* value = full.valuePtr();
  std::vector<StorageIndex> next(outer, outer + n);
  for (Eigen::Index J = 0; J < n; ++J)
    for (StorageIndex t = u_outer[J]; t < u_outer[J + 1]; ++t) {
      StorageIndex& slot = next[static_cast<std::size_t>(J)];
      inner[slot] = u_inner[t];
      value[slot++] = u_value[t];
    }
  for (Eigen::Index J = 0; J < n; ++J)
    for (StorageIndex t = u_outer[J]; t < u_outer[J + 1]; ++t)
      if (u_inner[t] < J) {
        StorageIndex& slot = next[static_cast<std::size_t>(u_inner[t])];
        inner[slot] = static_cast<StorageIndex>(J);
        value[slot++] = u_value[t];
      }
  return full;
}

SpMat galerkin_product(const SpMat& A, const SpMat& R) {
  const SpMat P = R.transpose();
  return mirror_upper(galerkin_upper(A, R, P));
}

}  // namespace

AggregationAmg::AggregationAmg(AmgOptions options) : options_(options) {
  if (!(options_.strength_threshold >= 0 && options_.strength_threshold < 1))
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: strength_threshold = " +
                                                format_number(options_.strength_threshold) + " must be in [0, 1)");
  if (options_.coarse_size < 1)
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: coarse_size = " + std::to_string(options_.coarse_size) +
                                                " must be at least 1");
  if (options_.max_levels < 1)
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: max_levels = " + std::to_string(options_.max_levels) +
                                                " must be at least 1");
  if (options_.presmooth < 0 || options_.postsmooth < 0 || options_.presmooth + options_.postsmooth == 0)
    throw Error(ErrorKind::InvalidArgument,
                "aggregation AMG: presmooth = " + std::to_string(options_.presmooth) + " and postsmooth = " +
                    std::to_string(options_.postsmooth) + " must be >= 0 and not both 0 (no smoother: singular M)");
}

AggregationAmg::~AggregationAmg() = default;
AggregationAmg::AggregationAmg(AggregationAmg&&) noexcept = default;
AggregationAmg& AggregationAmg::operator=(AggregationAmg&&) noexcept = default;

void AggregationAmg::compute(const Eigen::SparseMatrix<double>& A) {
  levels_.clear();
  coarse_.reset();
  nnz_.clear();
  if (A.rows() != A.cols() || A.rows() == 0)
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: the matrix is " + std::to_string(A.rows()) + " x " +
                                                std::to_string(A.cols()) + "; it must be square and not empty");
  // Levels are filled in place and never moved: Eigen 3.4's SparseMatrix has no move
  // constructor, so moving a Level would copy its matrices. Hence the reserve, and swaps below.
  std::vector<Level> levels;
  levels.reserve(static_cast<std::size_t>(std::min(options_.max_levels, 64)));
  std::vector<long long> nnz;
  SpMat current = compressed_sorted(A);
  double theta = options_.strength_threshold;
  for (;;) {
    const std::size_t index = levels.size();
    Level& level = levels.emplace_back();
    level.diagonal = checked_diagonal_positions(current, index);
    Eigen::VectorXd diag = diagonal_values(current, level.diagonal);
    nnz.push_back(static_cast<long long>(current.nonZeros()));
    level.inv_diag = diag.cwiseInverse();
    if (index > 0) {  // the finest level works on solve()'s argument and result
      level.x.resize(current.rows());
      level.b.resize(current.rows());
    }
    bool coarsest = current.rows() <= options_.coarse_size || static_cast<int>(index) + 1 >= options_.max_levels;
    SpMat coarser;
    if (!coarsest) {
      const Eigen::VectorXd sqrt_diag = diag.cwiseSqrt();
      const std::vector<char> strong = strong_connections(current, sqrt_diag, theta);
      const Aggregates aggregates = aggregate(current, strong, sqrt_diag);
      coarsest = aggregates.count == 0;  // every row isolated: nothing to coarsen
      if (!coarsest) {
        const Eigen::VectorXd filtered_diag = filtered_diagonal(current, strong, std::move(diag));
        const double rho = spectral_radius(current, strong, filtered_diag, sqrt_diag);
        SpMat restriction = smoothed_restriction(current, strong, aggregates, level.inv_diag, filtered_diag,
                                                 4.0 / (3.0 * rho), kTruncation);
        level.R.swap(restriction);
        SpMat galerkin = galerkin_product(current, level.R);
        coarser.swap(galerkin);
      }
    }
    if (coarsest) {
      auto ldlt = std::make_unique<Eigen::SimplicialLDLT<SpMat>>(current);
      if (ldlt->info() != Eigen::Success)
        throw Error(ErrorKind::NumericalFailure, level_name(index) + " (coarsest, " + std::to_string(current.rows()) +
                                                     " unknowns): the LDLT factorisation failed: the matrix is singular");
      if (!(ldlt->vectorD().minCoeff() > 0))
        throw Error(ErrorKind::NumericalFailure, level_name(index) + " (coarsest, " + std::to_string(current.rows()) +
                                                     " unknowns): the LDLT factorisation has a pivot of " +
                                                     format_number(ldlt->vectorD().minCoeff()) +
                                                     ": the matrix is not positive definite");
      level.diagonal.clear();
      coarse_ = std::move(ldlt);
      break;
    }
    level.A.swap(current);
    current.swap(coarser);
    theta *= kThresholdFactorPerLevel;
  }
  levels_ = std::move(levels);
  nnz_ = std::move(nnz);
}

int AggregationAmg::levels() const { return static_cast<int>(levels_.size()); }

double AggregationAmg::operator_complexity() const {
  if (nnz_.empty()) return 0;
  double total = 0;
  for (long long k : nnz_) total += static_cast<double>(k);
  return total / static_cast<double>(nnz_.front());
}

Eigen::VectorXd AggregationAmg::solve(const Eigen::VectorXd& r) const {
  if (!coarse_) throw Error(ErrorKind::InvalidArgument, "aggregation AMG: solve() before a successful compute()");
  if (r.size() != levels_.front().inv_diag.size())
    throw Error(ErrorKind::InvalidArgument, "aggregation AMG: the vector has " + std::to_string(r.size()) +
                                                " entries; the matrix has " +
                                                std::to_string(levels_.front().inv_diag.size()) + " rows");
  Eigen::VectorXd z(r.size());
  cycle(0, r, z);
  return z;
}

// The first forward Gauss-Seidel sweep from x = 0: x_i = (b_i - sum_{j<i} a_ij x_j) / a_ii, which
// reads only the part of column i (= row i) above the diagonal.
void AggregationAmg::forward_gauss_seidel_from_zero(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const StorageIndex* outer = l.A.outerIndexPtr();
  const StorageIndex* inner = l.A.innerIndexPtr();
  const double* value = l.A.valuePtr();
  const StorageIndex* diagonal = l.diagonal.data();
  const Eigen::Index n = l.A.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = b[i];
    for (StorageIndex k = outer[i]; k < diagonal[i]; ++k) s -= value[k] * x[inner[k]];
    x[i] = s * l.inv_diag[i];
  }
}

// A further forward sweep: x_i += (b_i - (A x)_i) / a_ii for i ascending.
void AggregationAmg::forward_gauss_seidel(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const StorageIndex* outer = l.A.outerIndexPtr();
  const StorageIndex* inner = l.A.innerIndexPtr();
  const double* value = l.A.valuePtr();
  const Eigen::Index n = l.A.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = b[i];
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) s -= value[k] * x[inner[k]];
    x[i] += s * l.inv_diag[i];
  }
}

// The same for i descending: the A-adjoint of the forward sweep, which makes the V-cycle symmetric.
void AggregationAmg::backward_gauss_seidel(const Level& l, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const StorageIndex* outer = l.A.outerIndexPtr();
  const StorageIndex* inner = l.A.innerIndexPtr();
  const double* value = l.A.valuePtr();
  for (Eigen::Index i = l.A.rows() - 1; i >= 0; --i) {
    double s = b[i];
    for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) s -= value[k] * x[inner[k]];
    x[i] += s * l.inv_diag[i];
  }
}

// b_c = R (b - A x): the residual row by row, scattered through column i of R. After exactly one
// forward sweep from zero, row i's residual was 0 when x_i was set and only the later x_j
// (j > i) changed it, so it is -sum_{j>i} a_ij x_j: the part of the column below the diagonal.
void AggregationAmg::restrict_residual(const Level& l, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                                       bool after_one_sweep, Eigen::VectorXd& coarse_b) const {
  const StorageIndex* outer = l.A.outerIndexPtr();
  const StorageIndex* inner = l.A.innerIndexPtr();
  const double* value = l.A.valuePtr();
  const StorageIndex* diagonal = l.diagonal.data();
  const StorageIndex* r_outer = l.R.outerIndexPtr();
  const StorageIndex* r_inner = l.R.innerIndexPtr();
  const double* r_value = l.R.valuePtr();
  const Eigen::Index n = l.A.rows();
  coarse_b.setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    double residual = 0;
    if (after_one_sweep) {
      for (StorageIndex k = diagonal[i] + 1; k < outer[i + 1]; ++k) residual -= value[k] * x[inner[k]];
    } else {
      residual = b[i];
      for (StorageIndex k = outer[i]; k < outer[i + 1]; ++k) residual -= value[k] * x[inner[k]];
    }
    for (StorageIndex k = r_outer[i]; k < r_outer[i + 1]; ++k) coarse_b[r_inner[k]] += r_value[k] * residual;
  }
}

// x += P x_c: row i of P is column i of R.
void AggregationAmg::prolongate_add(const Level& l, const Eigen::VectorXd& coarse_x, Eigen::VectorXd& x) const {
  const StorageIndex* r_outer = l.R.outerIndexPtr();
  const StorageIndex* r_inner = l.R.innerIndexPtr();
  const double* r_value = l.R.valuePtr();
  const Eigen::Index n = l.A.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double correction = 0;
    for (StorageIndex k = r_outer[i]; k < r_outer[i + 1]; ++k) correction += r_value[k] * coarse_x[r_inner[k]];
    x[i] += correction;
  }
}

// V-cycle on `level` for A x = b from x = 0.
void AggregationAmg::cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (level + 1 == levels_.size()) {
    x = coarse_->solve(b);
    return;
  }
  const Level& l = levels_[level];
  const Level& c = levels_[level + 1];
  if (options_.presmooth > 0) {
    forward_gauss_seidel_from_zero(l, b, x);
    for (int s = 1; s < options_.presmooth; ++s) forward_gauss_seidel(l, b, x);
  } else {
    x.setZero();
  }
  restrict_residual(l, b, x, options_.presmooth == 1, c.b);
  cycle(level + 1, c.b, c.x);
  prolongate_add(l, c.x, x);
  for (int s = 0; s < options_.postsmooth; ++s) backward_gauss_seidel(l, b, x);
}

}  // namespace pb::pore
