// Entry point of the `valveplan` program.
//
// Threads: one per run unless OMP_NUM_THREADS says otherwise. On this project's 2-core
// machines, OpenMP and BLAS threads inside one run were measured 3-8x slower as soon as
// anything else ran (busy-waiting threads); parallelism comes from running cases
// concurrently (batches), each single-threaded.
#include "app/cli.hpp"
#include "app/process_settings.hpp"

int main(int argc, char** argv) {
  valveplan::app::apply_process_settings();
  return valveplan::app::run_cli(argc, argv);
}
