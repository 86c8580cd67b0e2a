// rlbridge_abort_helper: a stand-in for a test that aborts with a child still running. It starts
// `sleep 600` through ChildProcess, prints "child <pid>" and calls std::abort(), so no
// destructor runs; ChildProcess's signal path must still kill the child.
#include <cstdio>
#include <cstdlib>

#include "tests/net/support/child_process.h"

int main() {
  rlbridge::testing::ChildProcess child({"/bin/sleep", "600"});
  std::printf("child %d\n", static_cast<int>(child.pid()));
  std::fflush(stdout);
  std::abort();
}
