// ChildProcess leaves nothing running behind a test: not what its child started, not even when
// the test process aborts without running a destructor.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "tests/net/support/child_process.h"

namespace rlbridge::testing {
namespace {

constexpr std::chrono::seconds kDeadline{10};

// True once `pid` has exited (no such process, or a zombie waiting for a parent that is gone).
bool WaitUntilGone(pid_t pid) {
  const auto give_up_at = std::chrono::steady_clock::now() + kDeadline;
  for (;;) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!stat || !std::getline(stat, line)) return true;
    const auto close_paren = line.rfind(')');
    if (close_paren != std::string::npos && close_paren + 2 < line.size() && line[close_paren + 2] == 'Z') return true;
    if (std::chrono::steady_clock::now() >= give_up_at) return false;
    // Bounds how late we notice the exit; not part of any assertion.
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

TEST(ChildProcess, ChildLeadsItsOwnProcessGroup) {
  ChildProcess child({"/bin/sleep", "600"});
  EXPECT_EQ(::getpgid(child.pid()), child.pid());
}

TEST(ChildProcess, DestructorKillsWhatTheChildStarted) {
  pid_t grandchild = 0;
  {
    ChildProcess shell({"/bin/sh", "-c", "sleep 600 & echo started $!; wait"});
    const auto pid_text = shell.WaitForLineStartingWith("started ", kDeadline);
    ASSERT_TRUE(pid_text.has_value()) << "the shell printed no pid";
    grandchild = static_cast<pid_t>(std::stoi(*pid_text));
  }
  EXPECT_TRUE(WaitUntilGone(grandchild)) << "sleep " << grandchild << " outlived its ChildProcess";
}

TEST(ChildProcess, ChildrenOfAnAbortingTestProcessAreKilled) {
  ChildProcess helper({RLBRIDGE_ABORT_HELPER});
  const auto pid_text = helper.WaitForLineStartingWith("child ", kDeadline);
  ASSERT_TRUE(pid_text.has_value()) << "the helper printed no pid";
  const auto child = static_cast<pid_t>(std::stoi(*pid_text));
  const auto status = helper.WaitForExit(kDeadline);
  ASSERT_TRUE(status.has_value()) << "the helper did not abort";
  EXPECT_EQ(DescribeWaitStatus(*status), "killed by signal " + std::to_string(SIGABRT));
  EXPECT_TRUE(WaitUntilGone(child)) << "the aborted test's child " << child << " is still running";
}

}  // namespace
}  // namespace rlbridge::testing
