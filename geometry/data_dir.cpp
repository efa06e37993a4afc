/// \file data_dir.cpp
/// Run-time location of the data files (data_dir.hpp).

#include "geometry/data_dir.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace pmloci::geometry {
namespace fs = std::filesystem;

namespace {

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "mechanisms", ec);
}

fs::path canonical_or_empty(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  return ec ? fs::path() : c;
}

/// The running executable (/proc/self/exe).
fs::path executable() { return canonical_or_empty("/proc/self/exe"); }

/// The executable or shared object that holds this function (a Python extension module, say).
fs::path this_object() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_object), &info) == 0 || info.dli_fname == nullptr)
    return {};
  return canonical_or_empty(info.dli_fname);
}

bool inside(const fs::path& file, const fs::path& dir) {
  if (file.empty() || dir.empty()) return false;
  const std::string f = file.string(), d = dir.string();
  return f.size() > d.size() && f.compare(0, d.size(), d) == 0 && f[d.size()] == '/';
}

}  // namespace

fs::path data_dir() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("PMLOCI_DATA_DIR"); env != nullptr && *env != '\0') {
    if (holds_data(env)) return fs::path(env);
    throw std::runtime_error(std::string("PMLOCI_DATA_DIR=") + env +
                             " does not hold the pmloci data (no mechanisms/ directory)");
  }
  // <prefix>/bin/pmloci, <prefix>/lib/python3.X/site-packages/pmloci/_pmloci.so: the nearest
  // ancestor (at most 5 levels up) holding share/pmloci.
  for (const fs::path& object : {this_object(), executable()}) {
    fs::path dir = object.parent_path();
    for (int level = 0; level < 5 && !object.empty(); ++level) {
      dir = dir.parent_path();
      const fs::path candidate = dir / "share" / "pmloci";
      if (holds_data(candidate)) return candidate;
      if (level == 0) tried.push_back(candidate.string());
      if (dir == dir.root_path()) break;
    }
  }
#if defined(PMLOCI_SOURCE_DATA_DIR) && defined(PMLOCI_BUILD_TREE)
  const fs::path build_tree = canonical_or_empty(PMLOCI_BUILD_TREE);
  if ((inside(executable(), build_tree) || inside(this_object(), build_tree)) &&
      holds_data(PMLOCI_SOURCE_DATA_DIR))
    return fs::path(PMLOCI_SOURCE_DATA_DIR);
#endif
  std::string message = "pmloci data directory not found (looked in";
  for (std::size_t i = 0; i < tried.size(); ++i) message += (i ? ", " : " ") + tried[i];
  throw std::runtime_error(message + "); set PMLOCI_DATA_DIR to the directory holding mechanisms/");
}

fs::path generated_dir() {
  std::error_code ec;
  if (const fs::path installed = data_dir() / "generated"; fs::is_directory(installed, ec))
    return installed;
#ifdef PMLOCI_SOURCE_GENERATED_DIR
  if (fs::is_directory(PMLOCI_SOURCE_GENERATED_DIR, ec)) return fs::path(PMLOCI_SOURCE_GENERATED_DIR);
#endif
  throw std::runtime_error("pmloci generated locus files not found under " +
                           (data_dir() / "generated").string());
}

}  // namespace pmloci::geometry
