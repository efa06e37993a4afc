// Tests of `pmloci analyze` with its figures, equations and report (cli/analyze_command.cpp,
// cli/report.hpp): run the executable on the prototype, check every output and every link; the
// library is the oracle for the numbers.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/report.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "tests/plotting/figure_checks.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
using nlohmann::json;
namespace pt = pmloci::plotting::test;

const std::string kPrototype = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
constexpr double kDeg = M_PI / 180.0;

/// The prototype's output, computed once for the whole suite (one run takes a few seconds).
class AnalyzeOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    run_ = new RunResult(run_cli({"analyze", "--out", (*dir_ / "out").string()}));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
  }
  static fs::path out() { return *dir_ / "out"; }
  static TempDir* dir_;
  static RunResult* run_;
};
TempDir* AnalyzeOutput::dir_ = nullptr;
RunResult* AnalyzeOutput::run_ = nullptr;

TEST_F(AnalyzeOutput, ExitsZeroAndKeepsTheTable) {
  ASSERT_EQ(run_->exit_code, 0) << describe(*run_);
  EXPECT_NE(run_->out.find("x[mm]"), std::string::npos);
  EXPECT_NE(run_->out.find("24 poses"), std::string::npos);
  EXPECT_NE(run_->out.find("report: "), std::string::npos);
  // Nothing but DIR: the staging directory is gone.
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_->path())) names.insert(e.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"out"}));
}

// Oracle: the files on disk. Every figure listed in analysis.json has its SVG (well formed,
// with axis labels in mm or deg and drawn paths), PNG (not blank), script and data.
TEST_F(AnalyzeOutput, EveryFigureIsComplete) {
  ASSERT_EQ(run_->exit_code, 0) << describe(*run_);
  const json j = json::parse(pt::read_file((out() / "analysis.json").string()));
  const std::set<std::string> expected = {"sections",  "surface3d_case1", "surface3d_case2",
                                          "conic_map", "top_view",        "dexterity",
                                          "workspace_volume", "coupled_workspace"};
  std::set<std::string> keys;
  for (const auto& [key, files] : j["figures"].items()) {
    keys.insert(key);
    for (const char* kind : {"svg", "png", "script", "data"}) {
      EXPECT_TRUE(fs::is_regular_file(out() / files[kind].get<std::string>())) << key << " " << kind;
    }
    const std::string svg = pt::read_file((out() / files["svg"].get<std::string>()).string());
    EXPECT_EQ(pt::xml_nesting_error(svg), "") << key;
    EXPECT_TRUE(svg.find("[mm]") != std::string::npos || svg.find("[deg]") != std::string::npos)
        << key;
    EXPECT_GE(pt::count_of(svg, "<path"), 3u) << key;
    const pt::PngInfo png = pt::png_info((out() / files["png"].get<std::string>()).string());
    EXPECT_TRUE(png.is_png) << key;
    EXPECT_GE(png.width, 640u) << key;
    EXPECT_GE(png.height, 500u) << key;
    EXPECT_GT(png.bytes, 10000u) << key << " looks blank";
  }
  EXPECT_EQ(keys, expected);
  // The sections figure: three panels, with both loci in its legend.
  const std::string sections = pt::read_file((out() / "sections.svg").string());
  EXPECT_EQ(pt::count_of(sections, "x [mm]"), 3u);
  EXPECT_NE(sections.find("case 1"), std::string::npos);
  EXPECT_NE(sections.find("case 2"), std::string::npos);
  EXPECT_EQ(pt::png_info((out() / "sections.png").string()).width, 1260u);
}

// Oracle: loci::coupled_workspace at the report's setting, (x, y, psi) = (0, 0, phi_av) with
// phi_av = 0 for the prototype (alpha1 = 0), thesis resolution: V2 in analysis.json; the
// figure (Fig. 3.8) is linked from index.html and its title carries V2.
TEST_F(AnalyzeOutput, CoupledWorkspaceFigureIsLinked) {
  ASSERT_EQ(run_->exit_code, 0) << describe(*run_);
  const json j = json::parse(pt::read_file((out() / "analysis.json").string()));
  const json& c = j["coupled_workspace"];
  ASSERT_FALSE(c["empty"].get<bool>());
  const pmloci::geometry::Mechanism m = pmloci::geometry::load_mechanism(kPrototype);
  const pmloci::loci::CoupledWorkspace w = pmloci::loci::coupled_workspace(m, 0, 0, 0);
  EXPECT_EQ(c["psi"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["volume_m_rad2"].get<double>(), w.volume);
  EXPECT_EQ(c["planes"].get<std::size_t>(), w.sections.size());
  EXPECT_EQ(j["figures"]["coupled_workspace"]["png"], "coupled_workspace.png");
  const std::string html = pt::read_file((out() / "index.html").string());
  std::set<std::string> linked;
  for (const std::string& l : pmloci::cli::html_links(html)) linked.insert(l);
  for (const char* f : {"coupled_workspace.svg", "coupled_workspace.png", "coupled_workspace.gp",
                        "coupled_workspace.dat"}) {
    EXPECT_EQ(linked.count(f), 1u) << f;
  }
  EXPECT_NE(html.find("Workspace at constant (x, y, psi)"), std::string::npos);
  const std::string svg = pt::read_file((out() / "coupled_workspace.svg").string());
  char v2[64];
  std::snprintf(v2, sizeof v2, "V2 (3.21) = %.4g m rad^2", w.volume);
  EXPECT_NE(svg.find(v2), std::string::npos) << v2;
  EXPECT_EQ(pt::count_of(svg, "X = θ cos(φ) [deg]"), 2u);
}

// Oracle: the report's own links and the directory listing: every href/src resolves inside
// DIR, and every output file is linked.
TEST_F(AnalyzeOutput, ReportLinksEverything) {
  ASSERT_EQ(run_->exit_code, 0) << describe(*run_);
  const std::string index = (out() / "index.html").string();
  ASSERT_TRUE(fs::is_regular_file(index));
  EXPECT_EQ(pmloci::cli::broken_links(index), std::vector<std::string>{});
  const std::string html = pt::read_file(index);
  EXPECT_EQ(pt::xml_nesting_error(html.substr(html.find("<html"))), "");
  std::set<std::string> linked;
  for (const std::string& l : pmloci::cli::html_links(html)) linked.insert(l);
  for (const auto& e : fs::recursive_directory_iterator(out())) {
    if (!e.is_regular_file()) continue;
    const std::string name = fs::relative(e.path(), out()).string();
    if (name == "index.html") continue;
    EXPECT_EQ(linked.count(name), 1u) << name << " is not linked from index.html";
  }
  EXPECT_NE(html.find("pmloci 0.1.0"), std::string::npos);
  EXPECT_NE(html.find(kPrototype), std::string::npos);
  EXPECT_NE(html.find("(10, 30, 30) deg (default"), std::string::npos);
}

// Oracle: the generated family kernel. The prototype's vectors are the equilateral family with
// r = 280 mm, b = 120 sqrt(3) mm to the file's 3 decimals; the conic derived exactly from the
// file by analyze must match loci::conic_5a of that family member (to the decimals' 1e-5).
TEST_F(AnalyzeOutput, EquationsAndConicMatchTheFamilyKernel) {
  ASSERT_EQ(run_->exit_code, 0) << describe(*run_);
  const json j = json::parse(pt::read_file((out() / "analysis.json").string()));
  EXPECT_EQ(j["poses"].size(), 24u);
  const std::string tex = pt::read_file((out() / "prototype_table_3_1_type2.tex").string());
  // Each case as its content factors times the primitive part, det_N = C_N P_N.
  EXPECT_NE(tex.find("\\[ C_1 = "), std::string::npos);
  EXPECT_NE(tex.find("\\[ P_2(x, y, z) = "), std::string::npos);
  const std::string hpp = pt::read_file((out() / "prototype_table_3_1_type2.gen.hpp").string());
  EXPECT_NE(hpp.find("template <class Scalar>"), std::string::npos);
  pmloci::geometry::Mechanism m = pmloci::geometry::load_mechanism(kPrototype);
  m.family = pmloci::geometry::EquilateralFamily{0.280, 0.120 * std::sqrt(3.0), 0, 45 * kDeg};
  // The figures' default orientation, mesh::default_orientation_deg() = (10, 30, 30) deg.
  const Eigen::Matrix3d Q = pmloci::geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
  const pmloci::loci::Conic5a k = pmloci::loci::conic_5a(m, Q);
  const json& conic = j["type2_loci"]["conic_5a"];
  EXPECT_NEAR(conic["delta_normalised"].get<double>(), k.delta_normalised,
              1e-4 * std::abs(k.delta_normalised));
  EXPECT_EQ(conic["kind"], k.delta > 0 ? "elliptic" : "hyperbolic");
  // The top view's pose is on the case-1 locus: the traces meet (condition 5a).
  EXPECT_TRUE(j["type2_loci"]["top_view"]["concurrent"].get<bool>());
  EXPECT_LT(j["type2_loci"]["top_view"]["max_trace_distance"].get<double>(), 1e-3);  // mm
  // Every reachable pose of the list is classified exactly; the generic ones are regular.
  int classified = 0;
  for (const json& p : j["poses"]) {
    if (!p["reachable"].get<bool>()) continue;
    ASSERT_TRUE(p.contains("exact_classification"));
    EXPECT_EQ(p["exact_classification"]["rank"].get<int>(), 6);
    ++classified;
  }
  EXPECT_EQ(classified, j["summary"]["reachable"].get<int>());
}

TEST(AnalyzeCli, BadOrientationLeavesNothing) {
  TempDir dir;
  const fs::path out = dir / "out";
  for (const std::string bad : {"1,2", "a,b,c", "10,nan,0"}) {
    const RunResult r = run_cli({"analyze", "--out", out.string(), "--orientation", bad});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find("--orientation"), std::string::npos) << describe(r);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_FALSE(fs::exists(out));
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir.path())) names.insert(e.path().filename());
    EXPECT_TRUE(names.empty()) << bad;
  }
}

TEST(AnalyzeCli, NoFiguresWritesAnalysisOnly) {
  TempDir dir;
  const RunResult r = run_cli({"analyze", "--out", (dir / "o").string(), "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "o")) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"analysis.json"});
}

// --- robustness: skipped figures, kills, concurrent runs, full file system ------------------

/// The names in `dir` (not recursive).
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename());
  return names;
}

// Item: a small workspace (optimum 1 at (45, 20, 45) deg) once made gnuplot fail and the whole
// report with it. A figure that cannot be drawn is skipped with a note; the report is complete.
// Oracle: the report's own links and its notes in analysis.json.
TEST(AnalyzeCli, SmallWorkspaceSkipsWhatCannotBeDrawn) {
  TempDir dir;
  const fs::path out = dir / "out";
  const RunResult r = run_cli(
      {"analyze", PMLOCI_DATA_DIR "/mechanisms/optimum_1_constant_orientation_table_3_2.json",
       "--orientation", "45,20,45", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(pmloci::cli::broken_links((out / "index.html").string()).empty());
  const json j = json::parse(pt::read_file((out / "analysis.json").string()));
  ASSERT_TRUE(j.contains("notes"));
  const std::string html = pt::read_file((out / "index.html").string());
  for (const auto& note : j["notes"]) {
    EXPECT_NE(html.find(pmloci::cli::html_escape(note.get<std::string>())), std::string::npos)
        << note;
  }
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"out"}));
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
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// The orientation (phi of the first listed orientation) of the analysis in DIR.
double listed_phi(const fs::path& dir) {
  const json j = json::parse(pt::read_file((dir / "analysis.json").string()));
  return j["inputs"]["orientations"][0]["phi"].get<double>();
}

/// Every file of a complete report of DIR: analysis.json, index.html and everything it links.
void expect_complete(const fs::path& dir, const std::string& what) {
  ASSERT_TRUE(fs::is_regular_file(dir / "analysis.json")) << what;
  ASSERT_TRUE(fs::is_regular_file(dir / "index.html")) << what;
  EXPECT_TRUE(pmloci::cli::broken_links((dir / "index.html").string()).empty()) << what;
}

// Item: a kill at any moment leaves DIR either the previous content or the complete new one,
// never partial or mixed; SIGINT and SIGTERM leave no staging directory; a SIGKILL's leftovers
// are removed by the next run. Oracle: the previous DIR (a copy of the file list and of its
// analysis.json) and a complete run of the new request.
TEST(AnalyzeCli, KillsLeaveThePreviousOrTheCompleteNewContent) {
  TempDir dir;
  const fs::path out = dir / "out";
  // The previous content: the default run; the new request: another orientation.
  const RunResult previous = run_cli({"analyze", "--out", out.string()});
  ASSERT_EQ(previous.exit_code, 0) << describe(previous);
  const std::set<std::string> previous_names = names_in(out);
  const std::string previous_json = pt::read_file((out / "analysis.json").string());
  const std::vector<std::string> request = {"analyze", "--out", out.string(), "--orientation",
                                            "5,5,5"};
  const auto start = std::chrono::steady_clock::now();
  {
    TempDir reference;
    std::vector<std::string> args = request;
    args[2] = (reference / "out").string();
    ASSERT_EQ(run_cli(args).exit_code, 0);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 random(20261223);
  std::uniform_real_distribution<double> moment(0.0, 1.05 * seconds);
  bool saw_new = false;
  for (const int signo : {SIGINT, SIGTERM, SIGKILL, SIGINT, SIGTERM, SIGKILL}) {
    const double at = moment(random);
    const pid_t pid = spawn_cli(request);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    ::kill(pid, signo);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const std::string what = "signal " + std::to_string(signo) + " after " + std::to_string(at) +
                             " s of " + std::to_string(seconds) + " s";
    ASSERT_TRUE(fs::is_directory(out)) << what;
    if (listed_phi(out) == 5.0) {
      saw_new = true;
      expect_complete(out, what);
    } else {
      EXPECT_EQ(names_in(out), previous_names) << what;
      EXPECT_EQ(pt::read_file((out / "analysis.json").string()), previous_json) << what;
    }
    if (signo != SIGKILL) {
      EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"out"})) << what;
    }
    // Back to the previous content for the next kill.
    if (saw_new) {
      const RunResult again = run_cli({"analyze", "--out", out.string()});
      ASSERT_EQ(again.exit_code, 0) << describe(again);
      saw_new = false;
    }
  }
  // The next complete run removes a SIGKILL's leftovers.
  const RunResult last = run_cli(request);
  ASSERT_EQ(last.exit_code, 0) << describe(last);
  expect_complete(out, "last run");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"out"}));
}

// Item: two runs into one DIR at once both succeed; DIR is then one complete run, not a mix.
TEST(AnalyzeCli, TwoRunsIntoOneDirAtOnce) {
  TempDir dir;
  const fs::path out = dir / "out";
  const pid_t a = spawn_cli({"analyze", "--out", out.string(), "--orientation", "5,5,5"});
  const pid_t b = spawn_cli({"analyze", "--out", out.string(), "--orientation", "10,10,10"});
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  int status_a = 0, status_b = 0;
  ASSERT_EQ(::waitpid(a, &status_a, 0), a);
  ASSERT_EQ(::waitpid(b, &status_b, 0), b);
  EXPECT_TRUE(WIFEXITED(status_a) && WEXITSTATUS(status_a) == 0);
  EXPECT_TRUE(WIFEXITED(status_b) && WEXITSTATUS(status_b) == 0);
  expect_complete(out, "after two runs");
  const double phi = listed_phi(out);
  EXPECT_TRUE(phi == 5.0 || phi == 10.0) << phi;
  // The figures are those of the analysis beside them.
  const std::string html = pt::read_file((out / "index.html").string());
  EXPECT_NE(html.find(phi == 5.0 ? "(5, 5, 5) deg" : "(10, 10, 10) deg"), std::string::npos);
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"out"}));
}

// Item: on a full file system analyze fails with exit 1 naming the file in DIR (not the staging
// directory) and the system's reason, ENOSPC; nothing is left, not even an empty directory.
// Oracle: a 4 KiB tmpfs, too small for analysis.json.
TEST(AnalyzeCli, FullFileSystemLeavesNothingAndNamesEnospc) {
  TempDir dir;
  const fs::path mnt = dir / "mnt";
  fs::create_directory(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=4k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root / CAP_SYS_ADMIN)";
  }
  const fs::path out = mnt / "a" / "out";
  const RunResult r = run_cli({"analyze", "--out", out.string(), "--no-figures"});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find((out / "analysis.json").string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".pmloci-"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(mnt));
  ::umount(mnt.c_str());
}

// Item: silent when stderr is not a terminal; on a terminal every step is shown, those over 1 s
// with their time. Oracle: the captured stderr, and a pseudo-terminal from script(1).
TEST(AnalyzeCli, ProgressOnATerminalOnly) {
  TempDir dir;
  const RunResult quiet = run_cli({"analyze", "--out", (dir / "q").string(), "--no-figures"});
  ASSERT_EQ(quiet.exit_code, 0) << describe(quiet);
  EXPECT_EQ(quiet.err, "");
  if (::access("/usr/bin/script", X_OK) != 0) GTEST_SKIP() << "no script(1) for a terminal";
  const std::string command = "/usr/bin/script -qec " +
                              quote(quote(PMLOCI_CLI_PATH) + " analyze --no-figures --out " +
                                    quote((dir / "t").string()) + " >/dev/null") +
                              " /dev/null > " + quote((dir / "tty.txt").string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string shown = pt::read_file((dir / "tty.txt").string());
  EXPECT_NE(shown.find("[1/3] inverse kinematics"), std::string::npos) << shown;
  EXPECT_NE(shown.find("[3/3] writing "), std::string::npos) << shown;
}

// Oracle: hand-written pages. The report escapes its text, links figures and files relative to
// DIR, and the link checker finds missing files, absolute paths and URLs.
TEST(Report, HtmlAndLinkChecker) {
  TempDir dir;
  pmloci::cli::Report report("a <title> & more", "9.9");
  report.add_input("file", "x\"y");
  report.add_section("S1", "text");
  report.add_figure("fig", "f.svg", "f.png", "f.gp", "f.dat");
  report.add_file("data.json", "numbers");
  const std::string html = report.html();
  EXPECT_NE(html.find("a &lt;title&gt; &amp; more"), std::string::npos);
  EXPECT_NE(html.find("x&quot;y"), std::string::npos);
  EXPECT_EQ(pt::xml_nesting_error(html.substr(html.find("<html"))), "");
  EXPECT_EQ(report.linked_paths(),
            (std::vector<std::string>{"f.svg", "f.png", "f.gp", "f.dat", "data.json"}));
  const std::vector<std::string> links = pmloci::cli::html_links(html);
  for (const std::string& p : report.linked_paths()) {
    EXPECT_NE(std::find(links.begin(), links.end(), p), links.end()) << p;
  }
  std::ofstream(dir / "index.html") << html;
  for (const char* f : {"f.svg", "f.png", "f.gp", "f.dat"}) std::ofstream(dir / f) << "x";
  EXPECT_EQ(pmloci::cli::broken_links((dir / "index.html").string()),
            std::vector<std::string>{"data.json"});
  std::ofstream(dir / "data.json") << "{}";
  EXPECT_EQ(pmloci::cli::broken_links((dir / "index.html").string()), std::vector<std::string>{});
  std::ofstream(dir / "bad.html") << "<a href=\"http://example.org/x\">x</a><img src=\"/etc/hostname\">"
                                     "<a href=\"#top\">t</a><a href=\"../index.html\">up</a>";
  EXPECT_EQ(pmloci::cli::broken_links((dir / "bad.html").string()),
            (std::vector<std::string>{"http://example.org/x", "../index.html", "/etc/hostname"}));
}

}  // namespace
