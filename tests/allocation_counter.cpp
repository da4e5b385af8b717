#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> g_allocations{0};
thread_local std::size_t t_allocations = 0;  // constant-initialised: no allocation to reach it

void count() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}
}  // namespace

namespace needlesteer::testing {
std::size_t allocation_count() { return g_allocations.load(std::memory_order_relaxed); }
std::size_t thread_allocation_count() { return t_allocations; }
}  // namespace needlesteer::testing

// A sanitizer's runtime (AddressSanitizer, ThreadSanitizer) owns malloc and operator new: count
// through its allocation hooks instead. g++ names them __SANITIZE_*__, clang __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define NEEDLESTEER_SANITIZER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define NEEDLESTEER_SANITIZER_ALLOCATOR 1
#endif
#endif

#if defined(NEEDLESTEER_SANITIZER_ALLOCATOR)
// Declared here: GCC 12 ships no sanitizer/allocator_interface.h (the runtime has the function).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void on_malloc(const volatile void* /*memory*/, std::size_t /*size*/) { count(); }
void on_free(const volatile void* /*memory*/) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace

#else
// Replacements of the C allocation functions, forwarding to glibc's own (__libc_*): every heap
// allocation passes through them, operator new and std::string as well as Eigen's dynamic
// matrices (which call std::malloc, not operator new) and the libraries' C code. An executable's
// definitions interpose on the shared libraries' calls too. The __libc_ names are glibc's.
// NOLINTBEGIN(clang-diagnostic-reserved-identifier)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}
// NOLINTEND(clang-diagnostic-reserved-identifier)

// NOLINTBEGIN(cppcoreguidelines-no-malloc,readability-inconsistent-declaration-parameter-name)
extern "C" {
void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t count_, std::size_t size) {
  count();
  return __libc_calloc(count_, size);
}
void* realloc(void* memory, std::size_t size) {
  count();
  return __libc_realloc(memory, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memory, std::size_t alignment, std::size_t size) {
  count();
  *memory = __libc_memalign(alignment, size);
  return *memory == nullptr ? 12 /* ENOMEM */ : 0;
}
}
// NOLINTEND(cppcoreguidelines-no-malloc,readability-inconsistent-declaration-parameter-name)
#endif
