#pragma once
// A function of a shared library already in the process, found by name: OpenMP's and OpenBLAS's
// controls, which come with CHOLMOD and with the BLAS the system selects (Debian's alternatives)
// rather than being linked here. Null when the process has none of that name (another OpenMP
// runtime or BLAS). glibc looks in the caller's scope, so a Python extension's own dependencies
// are found too.
#include <dlfcn.h>

namespace needlesteer::fem {

template <typename Function>
Function* loaded_function(const char* symbol) {
  // The C interface's only way from a symbol to a function pointer.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  return reinterpret_cast<Function*>(dlsym(RTLD_DEFAULT, symbol));
}

}  // namespace needlesteer::fem
