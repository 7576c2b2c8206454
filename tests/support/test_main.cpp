// The main() of every test executable: the process settings of the valveplan executables
// (app/process_settings.hpp: thread default, allocator), then GoogleTest.
#include <gtest/gtest.h>

#include "app/process_settings.hpp"

int main(int argc, char** argv) {
  valveplan::app::apply_process_settings();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
