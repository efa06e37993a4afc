#include "plotting/gnuplot.hpp"

#include <cstdio>
#include <stdexcept>

namespace pmloci::plotting {

void run_gnuplot(const std::string& dir, const std::string& script) {
  const std::string command = "cd '" + dir + "' && gnuplot '" + script + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run gnuplot");
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
  const int status = pclose(pipe);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + "): " + output);
  }
}

std::string gnuplot_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace pmloci::plotting
