#include "thread_pool_counter.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>

namespace {

std::atomic<std::size_t> g_entries{0};
thread_local std::size_t t_entries = 0;

// The next definition of the symbol after this executable's: the library's own.
template <class Function>
Function* next_definition(const char* name) {
  void* symbol = dlsym(RTLD_NEXT, name);
  if (symbol == nullptr) {
    std::abort();  // the library was not loaded: nothing could have called this
  }
  return reinterpret_cast<Function*>(
      symbol);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

void count_entry() {
  g_entries.fetch_add(1, std::memory_order_relaxed);
  ++t_entries;
}

}  // namespace

namespace needlesteer::testing {
std::size_t thread_pool_entries() { return g_entries.load(std::memory_order_relaxed); }
std::size_t thread_pool_entries_of_this_thread() { return t_entries; }
}  // namespace needlesteer::testing

// The C ABI of libgomp and of the reference BLAS and LAPACK (Fortran: every argument by address).
// NOLINTBEGIN(clang-diagnostic-reserved-identifier,readability-inconsistent-declaration-parameter-name)
extern "C" {

void GOMP_parallel(void (*body)(void*), void* data, unsigned threads, unsigned flags) {
  static auto* real =
      next_definition<void(void (*)(void*), void*, unsigned, unsigned)>("GOMP_parallel");
  count_entry();
  real(body, data, threads, flags);
}

void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc) {
  static auto* real = next_definition<decltype(dgemm_)>("dgemm_");
  count_entry();
  real(ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}

void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc) {
  static auto* real = next_definition<decltype(dsyrk_)>("dsyrk_");
  count_entry();
  real(uplo, trans, n, k, alpha, a, lda, beta, c, ldc);
}

void dtrsm_(const char* side, const char* uplo, const char* trans, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb) {
  static auto* real = next_definition<decltype(dtrsm_)>("dtrsm_");
  count_entry();
  real(side, uplo, trans, diag, m, n, alpha, a, lda, b, ldb);
}

void dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
            const int* lda, const double* x, const int* incx, const double* beta, double* y,
            const int* incy) {
  static auto* real = next_definition<decltype(dgemv_)>("dgemv_");
  count_entry();
  real(trans, m, n, alpha, a, lda, x, incx, beta, y, incy);
}

void dtrsv_(const char* uplo, const char* trans, const char* diag, const int* n, const double* a,
            const int* lda, double* x, const int* incx) {
  static auto* real = next_definition<decltype(dtrsv_)>("dtrsv_");
  count_entry();
  real(uplo, trans, diag, n, a, lda, x, incx);
}

void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info) {
  static auto* real = next_definition<decltype(dpotrf_)>("dpotrf_");
  count_entry();
  real(uplo, n, a, lda, info);
}

}  // extern "C"
// NOLINTEND(clang-diagnostic-reserved-identifier,readability-inconsistent-declaration-parameter-name)
