// Reliability of the pmloci tool under bad input, faults and large work: explicit empty or
// malformed option values, outputs that are symbolic links, FIFOs or "-", derived tables of
// another mechanism, signals at random moments (the output is the previous content or the
// complete new one, never partial, no temporary left behind), leftovers of SIGKILL, two runs into
// one output, a full and a read-only file system, and the memory of `jacobian --poses`.
// Oracles: a complete run of the same command (reference output), the file system state, the
// kernel's accounting of the child's peak memory (wait4).

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.hpp"

extern char** environ;

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

const std::string kData = PMLOCI_DATA_DIR;
const std::string kPrototype = kData + "/mechanisms/prototype_table_3_1.json";
const std::string kOptimum1 = kData + "/mechanisms/optimum_1_constant_orientation_table_3_2.json";
const std::string kFigure = kData + "/mechanisms/figure_b207_r300.json";  // equilateral family

/// A pose file of `n` reachable poses of the prototype (a grid around (0, 0, 300) mm).
std::string write_poses(const fs::path& path, int n, double z = 300.0) {
  std::ofstream out(path);
  out << "x,y,z,phi,theta,psi\n";
  for (int k = 0; k < n; ++k) {
    out << (k % 41) - 20 << "," << (k / 41 % 41) - 20 << "," << z + (k / 1681 % 10) << ","
        << (k % 7) << ",0,0\n";
  }
  return path.string();
}

/// Names in `dir` that look like temporaries of pmloci's outputs.
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos || name.find(".pmloci-") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

/// Starts `pmloci args...` with stdout and stderr to /dev/null; returns its pid.
pid_t spawn_cli(const std::vector<std::string>& args) {
  std::vector<std::string> all = {PMLOCI_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

/// Waits for `pid`; returns its wait status and stores its peak resident memory [kB].
int wait_cli(pid_t pid, long* max_rss_kb = nullptr) {
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  if (max_rss_kb != nullptr) *max_rss_kb = usage.ru_maxrss;
  return status;
}

// ---- Options ---------------------------------------------------------------------------------

// Each of these was silently taken as "not given" (or 0x10 as 16): now exit 2 naming the option.
TEST(ReliabilityCli, EmptyOrMalformedOptionValuesAreUsageErrors) {
  TempDir dir;
  const std::string out = (dir / "o").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"workspace", kPrototype, "--tolerance", "", "--out", out}, "--tolerance"},
      {{"workspace", kPrototype, "--resolution", "", "--out", out}, "--resolution"},
      {{"workspace", kPrototype, "--march-step", " ", "--out", out}, "--march-step"},
      {{"workspace", kOptimum1, "--coupled", "--psi", "", "--out", out}, "--psi"},
      {{"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--actuation", ""}, "--actuation"},
      {{"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--units="}, "--units"},
      {{"sections", kFigure, "--case", "1", "--ny", "0x10", "--out", out + ".csv"}, "--ny"},
      {{"sections", kFigure, "--case", "1", "--nx", "1e2", "--out", out + ".csv"}, "--nx"},
  };
  for (const auto& [args, option] : cases) {
    const RunResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << describe(r);
    EXPECT_TRUE(contains(r.err, option)) << describe(r);
  }
  EXPECT_FALSE(fs::exists(out));
  // A well-formed decimal integer is still accepted.
  const RunResult ok = run_cli({"sections", kFigure, "--case", "1", "--nx", "+12", "--ny", "12",
                                "--nz", "4", "--out", out + ".csv"});
  EXPECT_EQ(ok.exit_code, 0) << describe(ok);
}

// ---- Output targets ---------------------------------------------------------------------------

const std::vector<std::string> kIk = {"ik", kPrototype, "--pose", "0,0,300,10,0,0", "--output"};

std::vector<std::string> ik_to(const std::string& out) {
  std::vector<std::string> args = kIk;
  args.push_back(out);
  return args;
}

TEST(ReliabilityCli, OutputsThroughLinksFifosAndDash) {
  TempDir dir;
  const RunResult reference = run_cli({"ik", kPrototype, "--pose", "0,0,300,10,0,0"});
  ASSERT_EQ(reference.exit_code, 0) << describe(reference);
  ASSERT_TRUE(contains(reference.out, "\"joints\"") || !reference.out.empty());

  // "-" is stdout.
  const RunResult dash = run_cli(ik_to("-"));
  EXPECT_EQ(dash.exit_code, 0) << describe(dash);
  EXPECT_EQ(dash.out, reference.out);

  // A symbolic link to a file: the file is written, the link stays a link.
  write_text(dir / "target.json", "old\n");
  fs::create_symlink("target.json", dir / "link.json");
  RunResult r = run_cli(ik_to((dir / "link.json").string()));
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_text(dir / "target.json"), reference.out);

  // A dangling link: its target is created.
  fs::create_symlink(dir / "new.json", dir / "dangling.json");
  r = run_cli(ik_to((dir / "dangling.json").string()));
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.json"));
  EXPECT_EQ(read_text(dir / "new.json"), reference.out);

  // A FIFO is written in place (not replaced by a regular file).
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  r = run_cli(ik_to(fifo.string()));
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  EXPECT_EQ(received, reference.out);

  // A character device is written in place too; a directory is refused.
  r = run_cli(ik_to("/dev/null"));
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(fs::status("/dev/null").type(), fs::file_type::character);
  r = run_cli(ik_to(dir.path().string()));
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--output")) << describe(r);
  EXPECT_TRUE(temporaries(dir.path()).empty());
}

// ---- Derived tables ----------------------------------------------------------------------------

TEST(ReliabilityCli, LocusTableOfAnotherMechanismIsRefused) {
  TempDir dir;
  const fs::path table = dir / "other.loci.json";
  write_text(table, R"({"mechanism_fingerprint": "0123abcd", "mechanism": {"name": "another"},
    "case1": {"terms": [{"exponents": [2, 0, 0, 0, 0, 0, 0, 0, 0], "rational": "1", "value": 1}]}})");
  const RunResult r = run_cli({"sections", kPrototype, "--case", "1", "--loci", table.string(),
                               "--nx", "8", "--ny", "8", "--nz", "4", "--out",
                               (dir / "s.csv").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, table.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "0123abcd")) << r.err;
  EXPECT_TRUE(contains(r.err, "another")) << r.err;
  EXPECT_TRUE(contains(r.err, kPrototype)) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s.csv"));
}

// ---- Signals, SIGKILL leftovers, concurrent runs ---------------------------------------------

/// Kills `args` (writing `out`) at random moments with `sig`; after each run `out` must be the
/// previous content or `reference`, and (except after SIGKILL) no temporary may be left.
void kill_at_random_moments(const std::vector<std::string>& args, const fs::path& out,
                            const std::string& reference, int sig, int runs, int max_ms,
                            unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> delay(0, max_ms);
  for (int k = 0; k < runs; ++k) {
    write_text(out, "previous\n");
    const pid_t pid = spawn_cli(args);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay(random)));
    ::kill(pid, sig);
    const int status = wait_cli(pid);
    // Killed by the signal, finished before it, or (sweep) cancelled by SIGINT with exit 1.
    EXPECT_TRUE((WIFSIGNALED(status) && WTERMSIG(status) == sig) ||
                (WIFEXITED(status) && WEXITSTATUS(status) <= 1))
        << "status " << status;
    const std::string now = read_text(out);
    EXPECT_TRUE(now == "previous\n" || now == reference)
        << "partial output after signal " << sig << " (" << now.size() << " bytes)";
    if (sig != SIGKILL) {
      EXPECT_TRUE(temporaries(out.parent_path()).empty()) << temporaries(out.parent_path())[0];
    }
  }
}

TEST(ReliabilityCli, SignalsLeaveThePreviousOrTheCompleteOutput) {
  TempDir dir;
  const std::string poses = write_poses(dir / "poses.csv", 6000);
  const fs::path out = dir / "j.json";
  const std::vector<std::string> args = {"jacobian", kPrototype, "--poses", poses, "--output",
                                         out.string()};
  const RunResult full = run_cli(args);
  ASSERT_EQ(full.exit_code, 0) << describe(full);
  const std::string reference = read_text(out);
  ASSERT_GT(reference.size(), 1000000u);
  kill_at_random_moments(args, out, reference, SIGINT, 4, 400, 1);
  kill_at_random_moments(args, out, reference, SIGTERM, 4, 400, 2);
  kill_at_random_moments(args, out, reference, SIGKILL, 4, 400, 3);
  // The next run recognises the SIGKILL leftovers (their writer no longer exists) and removes
  // them.
  const RunResult again = run_cli(args);
  EXPECT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_EQ(read_text(out), reference);
  EXPECT_TRUE(temporaries(dir.path()).empty());
}

TEST(ReliabilityCli, SweepAndDeriveKilledAtRandomMoments) {
  TempDir dir;
  const fs::path sweep_out = dir / "s.csv";
  const std::vector<std::string> sweep = {"sweep", kOptimum1, "--alpha1", "30:50:3", "--r",
                                          "460:520:3", "--resolution", "19,13", "--out",
                                          sweep_out.string()};
  const RunResult full = run_cli(sweep);
  ASSERT_EQ(full.exit_code, 0) << describe(full);
  const std::string reference = read_text(sweep_out);
  kill_at_random_moments(sweep, sweep_out, reference, SIGINT, 3, 300, 4);
  kill_at_random_moments(sweep, sweep_out, reference, SIGTERM, 3, 300, 5);

  const fs::path derived = dir / "d";
  const std::vector<std::string> derive = {"derive", kPrototype, "--out", derived.string(),
                                           "--force"};
  const RunResult d = run_cli(derive);
  ASSERT_EQ(d.exit_code, 0) << describe(d);
  const fs::path table = derived / "prototype_table_3_1.loci.json";
  const std::string table_reference = read_text(table);
  // derivation_seconds differs between runs: compare without it.
  const auto strip_time = [](std::string text) {
    const auto at = text.find("\"derivation_seconds\"");
    if (at != std::string::npos) text.erase(at, text.find('\n', at) - at);
    return text;
  };
  std::mt19937 random(6);
  for (int k = 0; k < 3; ++k) {
    write_text(table, "previous\n");
    const pid_t pid = spawn_cli(derive);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 1500)(random)));
    ::kill(pid, k % 2 == 0 ? SIGINT : SIGTERM);
    wait_cli(pid);
    const std::string now = read_text(table);
    EXPECT_TRUE(now == "previous\n" || strip_time(now) == strip_time(table_reference));
    EXPECT_TRUE(temporaries(derived).empty());
  }
}

TEST(ReliabilityCli, StaleTemporariesOfDeadWritersAreRemoved) {
  TempDir dir;
  const fs::path out = dir / "ik.json";
  // A pid that does not exist now, and ours (alive: its temporary must stay).
  pid_t dead = 4000000;
  while (dead > 2 && (::kill(dead, 0) == 0 || errno != ESRCH)) --dead;
  const std::string stale = "ik.json.tmp-" + std::to_string(dead) + "-a1B2c3";
  const std::string alive = "ik.json.tmp-" + std::to_string(::getpid()) + "-a1B2c3";
  write_text(dir / stale, "partial");
  write_text(dir / alive, "partial");
  write_text(dir / "ik.json.tmp-notapid", "unrelated");
  const RunResult r = run_cli(ik_to(out.string()));
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_FALSE(fs::exists(dir / stale));
  EXPECT_TRUE(fs::exists(dir / alive));
  EXPECT_TRUE(fs::exists(dir / "ik.json.tmp-notapid"));
}

TEST(ReliabilityCli, TwoRunsIntoOneOutputAtOnce) {
  TempDir dir;
  const std::string a = write_poses(dir / "a.csv", 3000, 300.0);
  const std::string b = write_poses(dir / "b.csv", 3000, 310.0);
  const fs::path out = dir / "j.csv";
  const auto args = [&](const std::string& poses) {
    return std::vector<std::string>{"jacobian", kPrototype, "--poses", poses, "--format", "csv",
                                    "--output", out.string()};
  };
  ASSERT_EQ(run_cli(args(a)).exit_code, 0);
  const std::string ref_a = read_text(out);
  ASSERT_EQ(run_cli(args(b)).exit_code, 0);
  const std::string ref_b = read_text(out);
  ASSERT_NE(ref_a, ref_b);
  for (int k = 0; k < 3; ++k) {
    const pid_t p1 = spawn_cli(args(a));
    const pid_t p2 = spawn_cli(args(b));
    const int s1 = wait_cli(p1), s2 = wait_cli(p2);
    EXPECT_TRUE(WIFEXITED(s1) && WEXITSTATUS(s1) == 0);
    EXPECT_TRUE(WIFEXITED(s2) && WEXITSTATUS(s2) == 0);
    const std::string now = read_text(out);
    EXPECT_TRUE(now == ref_a || now == ref_b) << "mixed output of " << now.size() << " bytes";
    EXPECT_TRUE(temporaries(dir.path()).empty());
  }
}

// ---- Full and read-only file systems ---------------------------------------------------------

/// A small tmpfs mounted for the test (needs CAP_SYS_ADMIN; the test is skipped without it).
class SmallFileSystem {
 public:
  explicit SmallFileSystem(const fs::path& at, const char* size) : at_(at) {
    fs::create_directories(at_);
    const std::string options = std::string("size=") + size;
    mounted_ = ::mount("tmpfs", at_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool make_read_only() {
    return ::mount("tmpfs", at_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  fs::path at_;
  bool mounted_ = false;
};

TEST(ReliabilityCli, FullFileSystemLeavesNoDirectoryAndNamesTheDestination) {
  TempDir dir;
  const fs::path mnt = dir / "mnt";
  SmallFileSystem small(mnt, "8k");
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN)";
  write_text(mnt / "j.json", "previous\n");
  // derive: its outputs do not fit into 8 kB.
  RunResult r = run_cli({"derive", kPrototype, "--out", (mnt / "a" / "b").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, (mnt / "a" / "b").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_FALSE(fs::exists(mnt / "a"));
  // Fill the file system: workspace then cannot write its (small) files.
  {
    std::ofstream filler(mnt / "filler", std::ios::binary);
    const std::string block(512, 'x');
    for (int k = 0; k < 64 && filler; ++k) filler << block << std::flush;
  }
  r = run_cli({"workspace", kPrototype, "--resolution", "19,13", "--out", (mnt / "w").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, (mnt / "w").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_FALSE(fs::exists(mnt / "w"));
  // A single output file: no temporary left, the old content stays.
  r = run_cli({"jacobian", kPrototype, "--poses", write_poses(dir / "p.csv", 200), "--output",
               (mnt / "j.json").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, (mnt / "j.json").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_EQ(read_text(mnt / "j.json"), "previous\n");
  EXPECT_TRUE(temporaries(mnt).empty());
}

TEST(ReliabilityCli, ReadOnlyDirectoryIsARuntimeFailureNamingTheDestination) {
  TempDir dir;
  const fs::path mnt = dir / "mnt";
  SmallFileSystem small(mnt, "64k");
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN)";
  write_text(mnt / "ik.json", "previous\n");
  if (!small.make_read_only()) GTEST_SKIP() << "cannot remount read-only";
  RunResult r = run_cli(ik_to((mnt / "ik.json").string()));
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, (mnt / "ik.json").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "Read-only file system")) << r.err;
  EXPECT_EQ(read_text(mnt / "ik.json"), "previous\n");
  r = run_cli({"derive", kPrototype, "--out", (mnt / "d").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, (mnt / "d").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "Read-only file system")) << r.err;
}

// ---- Large work ------------------------------------------------------------------------------

// `jacobian --poses` held every pose's JSON tree (about 25 kB per pose): 10^5 poses took 2.4 GB.
// Streamed, the peak memory of 20 000 poses is that of 2 000 within a few MB.
TEST(ReliabilityCli, JacobianPosesMemoryDoesNotGrowWithThePoses) {
  TempDir dir;
  long small_kb = 0, large_kb = 0;
  for (const auto& [n, kb] : {std::pair<int, long*>{2000, &small_kb}, {20000, &large_kb}}) {
    const std::string poses = write_poses(dir / ("p" + std::to_string(n) + ".csv"), n);
    const pid_t pid = spawn_cli({"jacobian", kPrototype, "--poses", poses, "--output", "/dev/null"});
    const int status = wait_cli(pid, kb);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_LT(large_kb - small_kb, 16 * 1024) << small_kb << " kB vs " << large_kb << " kB";
}

}  // namespace
