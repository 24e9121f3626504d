// Process-wide heap settings for programs that run many Ipopt/MUMPS solves (the CLI, the
// benchmarks). Call once at the start of main(), before any solve.
#pragma once

namespace iceplan {

// MUMPS allocates and frees its factor workspace at every factorization (2-3 per Ipopt
// iteration). glibc serves blocks that large with mmap and returns them with munmap, so each
// factorization page-faults its workspace in again: on B15 that was 79k page faults and 1.3 s
// of system time in a 9 s run. Keeping large blocks on the heap and never trimming it cut
// that to 1.1k faults and 0.16 s (user time fell too, 7.95 -> 6.7 s).
void keep_large_allocations_on_the_heap();

}  // namespace iceplan
