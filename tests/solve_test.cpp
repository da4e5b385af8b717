// Linear solvers: CHOLMOD against Eigen's dense Cholesky, refactorisation, multi-RHS, failure
// reporting; preconditioned CG with a Jacobi and with an older-factorisation preconditioner.
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iterator>
#include <random>
#include <thread>
#include <utility>

#include <Eigen/Cholesky>

#include <catch2/catch.hpp>

#include "fem/solve/conjugate_gradient.hpp"
#include "fem/solve/loaded_function.hpp"
#include "fem/solve/sparse_cholesky.hpp"

using namespace needlesteer::fem;

namespace {

// 7-point Laplacian on an n^3 grid plus shift * I (lower triangle): SPD for shift > 0.
SymmetricLower laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double, int>> entries;
  const auto id = [n](int i, int j, int k) { return i + n * (j + n * k); };
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        entries.emplace_back(id(i, j, k), id(i, j, k), 6.0 + shift);
        if (i > 0) {
          entries.emplace_back(id(i, j, k), id(i - 1, j, k), -1.0);
        }
        if (j > 0) {
          entries.emplace_back(id(i, j, k), id(i, j - 1, k), -1.0);
        }
        if (k > 0) {
          entries.emplace_back(id(i, j, k), id(i, j, k - 1), -1.0);
        }
      }
    }
  }
  SymmetricLower A(n * n * n, n * n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

Eigen::MatrixXd dense(const SymmetricLower& A) {
  const Eigen::MatrixXd lower = Eigen::MatrixXd(A);
  return lower.selfadjointView<Eigen::Lower>();
}

}  // namespace

TEST_CASE("CHOLMOD solves agree with a dense Cholesky, for many right-hand sides", "[solve]") {
  const SymmetricLower A = laplacian(8, 0.1);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd B(A.rows(), 5);
  for (Eigen::Index i = 0; i < B.size(); ++i) {
    B.data()[i] = normal(rng);
  }
  SparseCholesky cholesky;
  cholesky.analyze(A);
  REQUIRE(cholesky.factorize(A).ok);
  Eigen::MatrixXd X;
  cholesky.solve(B, X);
  const Eigen::MatrixXd reference = dense(A).llt().solve(B);
  // Condition number of this matrix is ~10^2: agreement to 1e-12 relative is conservative.
  CHECK((X - reference).norm() <= 1e-12 * reference.norm());
  Eigen::VectorXd x;
  cholesky.solve(Eigen::VectorXd(B.col(2)), x);
  CHECK((x - reference.col(2)).norm() <= 1e-12 * reference.col(2).norm());
  CHECK(cholesky.factor_nonzeros() > static_cast<double>(A.nonZeros()));
}

TEST_CASE("CHOLMOD refactorises new values on the analysed pattern", "[solve]") {
  SymmetricLower A = laplacian(6, 0.1);
  SparseCholesky cholesky;
  cholesky.analyze(A);
  REQUIRE(cholesky.factorize(A).ok);
  for (int k = 0; k < A.outerSize(); ++k) {
    for (SymmetricLower::InnerIterator it(A, k); it; ++it) {
      if (it.row() == it.col()) {
        it.valueRef() += 1.0 + 0.01 * k;
      }
    }
  }
  REQUIRE(cholesky.factorize(A).ok);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0);
  Eigen::VectorXd x;
  cholesky.solve(b, x);
  CHECK((A.selfadjointView<Eigen::Lower>() * x - b).norm() <= 1e-12 * b.norm());
}

TEST_CASE("CHOLMOD reports an indefinite matrix with the failing column", "[solve]") {
  SymmetricLower A = laplacian(3, 0.1);
  A.coeffRef(13, 13) = -1.0;  // the centre node
  SparseCholesky cholesky;
  cholesky.analyze(A);
  const FactorStatus status = cholesky.factorize(A);
  CHECK_FALSE(status.ok);
  CHECK(status.failed_column >= 0);
  CHECK(status.message.find("not positive definite") != std::string::npos);
  CHECK_THROWS(
      cholesky.solve(Eigen::VectorXd::Ones(A.rows()), *std::make_unique<Eigen::VectorXd>()));
}

TEST_CASE("Preconditioned CG converges, and an older factorisation preconditions well", "[solve]") {
  const SymmetricLower A0 = laplacian(10, 0.05);
  // A1: the diagonal changed by up to 2 %.
  std::vector<Eigen::Triplet<double, int>> change;
  change.reserve(static_cast<std::size_t>(A0.rows()));
  for (int k = 0; k < A0.rows(); ++k) {
    change.emplace_back(k, k, 0.02 * std::sin(k) * A0.coeff(k, k));
  }
  SymmetricLower D(A0.rows(), A0.cols());
  D.setFromTriplets(change.begin(), change.end());
  const SymmetricLower A1 = A0 + D;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A1.rows());
  Eigen::VectorXd reference;
  SparseCholesky exact;
  exact.analyze(A1);
  REQUIRE(exact.factorize(A1).ok);
  exact.solve(b, reference);

  JacobiPreconditioner jacobi(A1);
  Eigen::VectorXd x_jacobi = Eigen::VectorXd::Zero(b.size());
  const CgResult with_jacobi = conjugate_gradient(A1, b, x_jacobi, jacobi, 1e-10, 1000);
  CHECK(with_jacobi.converged);

  SparseCholesky old;
  old.analyze(A0);
  REQUIRE(old.factorize(A0).ok);
  CholeskyPreconditioner previous(old);
  Eigen::VectorXd x_old = Eigen::VectorXd::Zero(b.size());
  const CgResult with_old = conjugate_gradient(A1, b, x_old, previous, 1e-10, 1000);
  CHECK(with_old.converged);
  // Residual 1e-10 with condition ~10^2 gives ~1e-8 relative error at most.
  CHECK((x_jacobi - reference).norm() <= 1e-8 * reference.norm());
  CHECK((x_old - reference).norm() <= 1e-8 * reference.norm());
  INFO("Jacobi " << with_jacobi.iterations << " iterations, old factor " << with_old.iterations);
  CHECK(with_old.iterations * 3 < with_jacobi.iterations);
}

TEST_CASE(
    "Preconditioned CG on many columns: each as alone, a zero column exact, and an indefinite "
    "matrix reported",
    "[solve]") {
  const SymmetricLower A = laplacian(10, 0.05);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(A.rows(), 3);
  B.col(0).setOnes();
  B(3, 2) = 1.0;  // one node's load; column 1 stays zero
  JacobiPreconditioner jacobi(A);
  CgWorkspace workspace;
  Eigen::MatrixXd X = Eigen::MatrixXd::Ones(A.rows(), 3);  // not the solution anywhere
  const CgResult together = conjugate_gradient(A, B, X, jacobi, 1e-10, 1000, workspace);
  REQUIRE(together.converged);
  CHECK(together.relative_residual <= 1e-10);
  CHECK(X.col(1).isZero(0.0));
  for (const Eigen::Index j : {0, 2}) {
    Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
    const CgResult alone = conjugate_gradient(A, Eigen::VectorXd(B.col(j)), x, jacobi, 1e-10, 1000);
    CHECK(alone.iterations <= together.iterations);  // the slowest column's count
    CHECK((X.col(j) - x).norm() <= 1e-12 * x.norm());
  }
  // Half the diagonal taken off: eigenvalues on both sides of zero, the diagonal (Jacobi) still
  // positive; the iteration meets negative curvature and says so.
  SymmetricLower shift(A.rows(), A.cols());
  shift.setIdentity();
  const SymmetricLower indefinite = A - 0.5 * A.coeff(0, 0) * shift;
  X.setZero();
  const CgResult result = conjugate_gradient(indefinite, B, X, jacobi, 1e-10, 1000, workspace);
  CHECK(result.indefinite);
  CHECK_FALSE(result.converged);
}

namespace {

// The threads of this process now (a thread that has exited is gone from the list).
std::size_t process_threads() {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator("/proc/self/task"),
                    std::filesystem::directory_iterator{}));
}

// Threads in the process before and right after a factorisation of A on a thread of its own
// (OpenMP's pools belong to the thread that opens the region and outlive it until that thread
// ends); that thread's OpenMP nesting limit is as it was after.
std::pair<std::size_t, std::size_t> threads_around_factorisation(const SymmetricLower& A) {
  auto* max_levels = loaded_function<int()>("omp_get_max_active_levels");
  REQUIRE(max_levels != nullptr);  // libgomp is in the process, under CHOLMOD
  std::pair<std::size_t, std::size_t> counts;
  bool ok = false;
  int levels_before = -1;
  int levels_after = -1;
  std::thread factorising([&] {
    counts.first = process_threads();
    levels_before = max_levels();
    SparseCholesky cholesky;
    cholesky.analyze(A);
    ok = cholesky.factorize(A).ok;
    counts.second = process_threads();
    levels_after = max_levels();
  });
  factorising.join();
  REQUIRE(ok);
  CHECK(levels_before > 0);
  CHECK(levels_after == levels_before);
  return counts;
}

}  // namespace

TEST_CASE("A factorisation starts no OpenMP threads: CHOLMOD's regions run serially", "[solve]") {
  // Supernodes wide enough that every OpenMP region of CHOLMOD's supernodal factorisation is
  // taken (each has a size threshold, of 64 to 1024 entries); CHOLMOD asks for 4 threads there
  // whatever omp_set_num_threads says (fem/solve/sparse_cholesky.cpp), which would leave 3 more
  // threads in the process. The first run on its own thread lets the BLAS start any pool it
  // starts on first use; the second, on a new thread once the first's have ended, is counted.
  const SymmetricLower A = laplacian(16, 0.1);
  const std::size_t at_rest = process_threads();
  threads_around_factorisation(A);
  for (int wait = 0; wait < 100 && process_threads() > at_rest; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto [before, after] = threads_around_factorisation(A);
  CHECK(after == before);
}

namespace {

std::atomic<int> g_terminations{0};
extern "C" void count_termination(int /*signal*/) { ++g_terminations; }

// SIGTERM handled by count_termination (restartable, SIGUSR1 masked while it runs) for the length
// of a test, then the default again.
class CountedTermination {
 public:
  CountedTermination() {
    struct sigaction action {};
    action.sa_handler = count_termination;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGUSR1);
    action.sa_flags = SA_RESTART;
    sigaction(SIGTERM, &action, nullptr);
    g_terminations = 0;
  }
  ~CountedTermination() { std::signal(SIGTERM, SIG_DFL); }
  CountedTermination(const CountedTermination&) = delete;
  CountedTermination& operator=(const CountedTermination&) = delete;
  CountedTermination(CountedTermination&&) = delete;
  CountedTermination& operator=(CountedTermination&&) = delete;
};

struct sigaction termination_action() {
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  return now;
}

void check_counted_termination(const struct sigaction& now) {
  CHECK(now.sa_handler == count_termination);
  CHECK((now.sa_flags & SA_RESTART) != 0);
  CHECK((now.sa_flags & SA_NODEFER) == 0);                            // not signal()'s System V
  CHECK((static_cast<unsigned>(now.sa_flags) & SA_RESETHAND) == 0U);  // meaning: one-shot
  CHECK(sigismember(&now.sa_mask, SIGUSR1) == 1);
}

}  // namespace

// The analysis runs METIS (both orderings are tried), which traps SIGABRT and SIGTERM with
// one-shot handlers and used to give the program's back one-shot: a daemon's second SIGTERM then
// killed it (fem/solve/metis_signals.hpp).
TEST_CASE("An analysis leaves the program's SIGTERM handler as it was: it takes every signal",
          "[solve][signals]") {
  const CountedTermination counted;
  SparseCholesky cholesky;
  cholesky.analyze(laplacian(8, 0.1));
  check_counted_termination(termination_action());
  std::raise(SIGTERM);
  std::raise(SIGTERM);
  CHECK(g_terminations == 2);
}

TEST_CASE("Analyses in two threads at once leave the program's SIGTERM handler installed",
          "[solve][signals]") {
  const CountedTermination counted;
  const SymmetricLower A = laplacian(8, 0.1);
  const auto analyse = [&A] {
    for (int i = 0; i < 20; ++i) {
      SparseCholesky cholesky;
      cholesky.analyze(A);
    }
  };
  std::thread other(analyse);
  analyse();
  other.join();
  check_counted_termination(termination_action());
}
