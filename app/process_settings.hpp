// Settings of the whole process that the valveplan executables (the program, the
// benchmarks and the test executables) apply first thing in main(): the libraries never change
// them, as a library must not decide how its host process threads or allocates.
#pragma once

namespace valveplan::app {

/// One OpenMP thread unless OMP_NUM_THREADS is set (see app/main.cpp), and glibc malloc
/// told to keep freed memory for reuse (see the source).
void apply_process_settings();

}  // namespace valveplan::app
