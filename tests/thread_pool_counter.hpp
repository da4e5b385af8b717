#pragma once
// Counts entries into the thread pools a control thread must never wait on (ARCHITECTURE.md
// section 3): OpenMP's parallel regions (GOMP_parallel, which CHOLMOD opens) and the BLAS and
// LAPACK routines CHOLMOD's supernodal factorisation and solves call (OpenBLAS's own threads).
// Linking thread_pool_counter.cpp into a test interposes on the shared libraries' calls (an
// executable's definitions come first in the dynamic linker's lookup) and forwards each call to
// the library's own function.
#include <cstddef>

namespace needlesteer::testing {

/// Calls so far, by every thread.
std::size_t thread_pool_entries();

/// Calls so far by the calling thread.
std::size_t thread_pool_entries_of_this_thread();

}  // namespace needlesteer::testing
