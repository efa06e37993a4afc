#pragma once
// Helpers shared by the command-line tests: a temporary directory, running the `pmloci`
// executable (PMLOCI_CLI_PATH) with its output captured, and reading files back.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace pmloci::cli::test {

namespace fs = std::filesystem;

/// A fresh temporary directory, removed with its content when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string name = (fs::temp_directory_path() / "pmloci_cli_test_XXXXXX").string();
    std::vector<char> buffer(name.begin(), name.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = buffer.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

/// The whole content of a file ("" if it cannot be read).
inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to `path` (replacing it).
inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// `s` quoted for /bin/sh.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Exit code and captured output of one run.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `pmloci args...` with stdout and stderr captured in a temporary directory.
inline RunResult run_cli(const std::vector<std::string>& args) {
  const TempDir capture;
  const fs::path out = capture / "stdout", err = capture / "stderr";
  std::string command = quote(PMLOCI_CLI_PATH);
  for (const std::string& a : args) command += " " + quote(a);
  command += " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// A run for a failure message.
inline std::string describe(const RunResult& r) {
  return "exit code " + std::to_string(r.exit_code) + "\nstdout:\n" + r.out.substr(0, 3000) +
         "\nstderr:\n" + r.err;
}

/// True iff `part` occurs in `text`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace pmloci::cli::test
