// Process-wide thread and allocator settings (see the header).
#include "app/process_settings.hpp"

#include <malloc.h>
#include <omp.h>

#include <cstdlib>

namespace valveplan::app {

// Allocator. A closure's factorizations and assemblies allocate and free the same large
// buffers at every Newton step: CHOLMOD's numeric factor of each new symbolic analysis
// (~10 MB at the default mesh, a new pattern nearly every step while contact pairs come and
// go) and the contact term's per-thread Hessian triplets. By default glibc serves blocks
// above its mmap threshold (128 kB, raised only as such blocks are freed) with fresh
// mappings and returns freed memory at the top of the heap above the trim threshold, so
// every step touched new pages, and on this VM's paravirtualized page faults that cost
// 6-8 % of the closure (perf: exc_page_fault under cholmod_super_numeric's memset and the
// contact term's add_block). Blocks up to 32 MB (the largest threshold glibc accepts on
// 64-bit) now come from the heap, which keeps up to 1 GB free at its top and grows 64 MB
// at a time. Measured (prolapse closure, default mesh, `OMP_NUM_THREADS=1
// valveplan-bench-closure`, this 2-core VM, alone, 2026-12-22): 57.4 s before, 49.8 s
// after, the same 304 Newton steps; contact term 4.41 -> 1.60 s, factorization 22.7 ->
// 18.7 s. The test executables apply the same settings (tests/support/test_main.cpp).
void apply_process_settings() {
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace valveplan::app
