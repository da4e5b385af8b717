#include "fem/solve/sparse_cholesky.hpp"

#include <cholmod.h>

#include <cstring>
#include <stdexcept>

#include "fem/solve/loaded_function.hpp"
#include "fem/solve/metis_signals.hpp"

namespace needlesteer::fem {

struct SparseCholesky::Impl {
  cholmod_common common{};
  cholmod_factor* L = nullptr;
  cholmod_dense* X = nullptr;  // solve2 workspaces, reused while the width stays the same
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
  bool numeric = false;
  Eigen::Index n = 0;

  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    // Both AMD and METIS's nested dissection tried, the better kept. CHOLMOD's default
    // tries METIS only when AMD's fill looks poor, and so keeps AMD on these tetrahedral gels up
    // to a few thousand nodes, where nested dissection needs 1.9 times fewer flops (at 1,800
    // nodes: 3.4e8 against 6.4e8, a factorisation of 44 ms against 51 to 60; docs/PERFORMANCE.md).
    // The analysis, once per mesh, costs the second ordering (about 10 ms there).
    common.nmethods = 3;  // method[0] is the given ordering, which is skipped: there is none
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    cholmod_free_factor(&L, &common);
    cholmod_free_dense(&X, &common);
    cholmod_free_dense(&Y, &common);
    cholmod_free_dense(&E, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  Impl(Impl&&) = delete;
  Impl& operator=(Impl&&) = delete;
};

namespace {

// CHOLMOD's supernodal factorisation opens OpenMP regions (clearing and scattering each
// supernode) with num_threads(CHOLMOD_OMP_NUM_THREADS), a constant of its build: 4 in SuiteSparse
// 5, whatever omp_set_num_threads or OMP_NUM_THREADS say. Four threads spinning at each region's
// barrier on fewer cores cost more than the loops (memory-bound; the flops are in the BLAS):
// measured at 600 nodes on 2 cores, `needlesteer run` took 3.5 s and 6.8 s of CPU with them
// against 2.05 s and 2.2 s without (docs/PERFORMANCE.md). A thread's regions run serially while
// its maximum of active levels is 0 (OpenMP 5: a value of the thread's data environment; per
// thread in libgomp since GCC 11). Set around each factorisation and restored after, so that the
// caller's thread (a Python program's, in a sync-mode run) keeps its own OpenMP as it was.
class SerialOpenMp {
 public:
  SerialOpenMp() {
    if (functions().set != nullptr && functions().get != nullptr) {
      previous_ = functions().get();
      if (previous_ != 0) {
        functions().set(0);
      }
    }
  }
  ~SerialOpenMp() {
    if (previous_ > 0) {
      functions().set(previous_);
    }
  }
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;
  SerialOpenMp(SerialOpenMp&&) = delete;
  SerialOpenMp& operator=(SerialOpenMp&&) = delete;

 private:
  struct Functions {
    void (*set)(int) = loaded_function<void(int)>("omp_set_max_active_levels");
    int (*get)() = loaded_function<int()>("omp_get_max_active_levels");
  };
  static const Functions& functions() {
    static const Functions found;  // looked up once, at the first factorisation
    return found;
  }
  int previous_ = 0;  ///< 0: nothing to restore
};

// A CHOLMOD view of an Eigen lower-triangular CSC matrix (no copy).
cholmod_sparse view(const SymmetricLower& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<std::size_t>(A.rows());
  s.ncol = static_cast<std::size_t>(A.cols());
  s.nzmax = static_cast<std::size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  s.i = const_cast<int*>(A.innerIndexPtr());  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  s.x = const_cast<double*>(A.valuePtr());    // NOLINT(cppcoreguidelines-pro-type-const-cast)
  s.stype = -1;                               // symmetric, lower triangle stored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

// A CHOLMOD view of a column-major dense block (no copy).
cholmod_dense view(const double* data, Eigen::Index rows, Eigen::Index cols) {
  cholmod_dense d{};
  d.nrow = static_cast<std::size_t>(rows);
  d.ncol = static_cast<std::size_t>(cols);
  d.nzmax = d.nrow * d.ncol;
  d.d = d.nrow;
  d.x = const_cast<double*>(data);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

}  // namespace

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyze(const SymmetricLower& A) {
  if (!A.isCompressed() || A.rows() != A.cols()) {
    throw std::invalid_argument("SparseCholesky::analyze: needs a square compressed matrix");
  }
  cholmod_free_factor(&impl_->L, &impl_->common);
  cholmod_sparse a = view(A);
  {
    const MetisSignalGuard metis;  // the ordering runs METIS (nmethods above)
    impl_->L = cholmod_analyze(&a, &impl_->common);
  }
  if (impl_->L == nullptr) {
    throw std::runtime_error("CHOLMOD analysis failed (status " +
                             std::to_string(impl_->common.status) + ")");
  }
  impl_->numeric = false;
  impl_->n = A.rows();
}

FactorStatus SparseCholesky::factorize(const SymmetricLower& A) {
  if (impl_->L == nullptr || A.rows() != impl_->n) {
    throw std::logic_error("SparseCholesky::factorize: analyze a matrix of this pattern first");
  }
  cholmod_sparse a = view(A);
  {
    const SerialOpenMp serial;
    cholmod_factorize(&a, impl_->L, &impl_->common);
  }
  FactorStatus status;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF) {
    status.failed_column = static_cast<int>(impl_->L->minor);
    status.message =
        "matrix not positive definite at column " + std::to_string(status.failed_column);
  } else if (impl_->common.status < CHOLMOD_OK) {
    status.message =
        "CHOLMOD factorisation failed (status " + std::to_string(impl_->common.status) + ")";
  } else {
    status.ok = true;
  }
  impl_->numeric = status.ok;
  return status;
}

void SparseCholesky::solve_block(const double* B, Eigen::Index cols, double* X) {
  if (!impl_->numeric) {
    throw std::logic_error("SparseCholesky::solve: no valid factorisation");
  }
  cholmod_dense b = view(B, impl_->n, cols);
  cholmod_solve2(CHOLMOD_A, impl_->L, &b, nullptr, &impl_->X, nullptr, &impl_->Y, &impl_->E,
                 &impl_->common);
  std::memcpy(X, impl_->X->x, sizeof(double) * static_cast<std::size_t>(impl_->n * cols));
}

void SparseCholesky::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) {
  if (B.rows() != impl_->n) {
    throw std::invalid_argument("SparseCholesky::solve: right-hand side has the wrong size");
  }
  X.resize(B.rows(), B.cols());
  solve_block(B.data(), B.cols(), X.data());
}

void SparseCholesky::solve_columns(const Eigen::MatrixXd& B, Eigen::Index cols,
                                   Eigen::MatrixXd& X) {
  if (B.rows() != impl_->n || X.rows() != impl_->n || B.cols() < cols || X.cols() < cols) {
    throw std::invalid_argument("SparseCholesky::solve_columns: the matrices have the wrong size");
  }
  solve_block(B.data(), cols, X.data());
}

void SparseCholesky::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (b.rows() != impl_->n) {
    throw std::invalid_argument("SparseCholesky::solve: right-hand side has the wrong size");
  }
  x.resize(b.rows());
  solve_block(b.data(), 1, x.data());
}

bool SparseCholesky::factorized() const { return impl_->numeric; }
Eigen::Index SparseCholesky::size() const { return impl_->n; }
double SparseCholesky::factor_nonzeros() const { return impl_->numeric ? impl_->common.lnz : 0.0; }

}  // namespace needlesteer::fem
