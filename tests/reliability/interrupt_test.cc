// SIGINT during `mvdc run` and `mvdc sweep`: exit status 130, every finished case kept whole,
// no partial file anywhere.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "mvdc-interrupt-XXXXXX").string();
    path = ::mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// Starts mvdc with `args`, waits until `ready` exists, sends SIGINT, returns the exit status.
int interrupt_when(const std::vector<std::string>& args, const fs::path& ready) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(MVDC_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (::chdir(MVDC_SOURCE_DIR) != 0) _exit(99);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(MVDC_CLI, argv.data());
    _exit(98);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(ready) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void expect_no_partial_file(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Interrupt, RunKeepsFinishedCasesWhole) {
  TempDir dir;
  const fs::path out = dir.path / "out";
  // the signal arrives once zeta_1 has finished (its summary exists): zeta_2 is cut short
  const int status = interrupt_when({"run", "graphs/paper/damping_sweep.yaml", "--case", "zeta_1", "--case", "zeta_2",
                                     "--set", "duration=12", "--no-plot", "--jobs", "1", "--out", out.string()},
                                    out / "zeta_1" / "summary.json");
  EXPECT_EQ(status, 130);
  EXPECT_TRUE(fs::exists(out / "zeta_1" / "trace.csv"));
  EXPECT_TRUE(fs::exists(out / "zeta_1" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "zeta_2" / "trace.csv"));
  EXPECT_FALSE(fs::exists(out / "zeta_2" / "summary.json"));
  expect_no_partial_file(out);
}

TEST(Interrupt, SweepKeepsFinishedRunsInAPartialSummary) {
  TempDir dir;
  const fs::path out = dir.path / "out";
  const int status = interrupt_when({"sweep", "graphs/paper/damping_sweep.yaml", "--case", "zeta_3", "--param",
                                     "sensors.force.dead_time=0,0.001,0.002,0.003,0.004,0.005,0.006,0.007,0.008,0.009",
                                     "--set", "duration=8", "--traces", "--jobs", "1", "--out", out.string()},
                                    out / "runs" / "0" / "summary.json");
  EXPECT_EQ(status, 130);
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  ASSERT_TRUE(fs::exists(out / "summary.partial.csv"));
  expect_no_partial_file(out);
}

}  // namespace
