#include "report/file_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace pmloci::report {

void write_file_atomically(const std::string& path, const std::string& text) {
  std::string name = path + ".tmp-XXXXXX";
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if (fd < 0) {
    throw OutputError(path + ": cannot create a temporary file in its directory: " +
                      std::strerror(errno));
  }
  const std::string temporary(buffer.data());
  const auto fail = [&](const std::string& what, int error, bool open) {
    if (open) ::close(fd);
    ::unlink(temporary.c_str());
    return OutputError(path + ": " + what + ": " + std::strerror(error));
  };
  // mkstemp creates the file with mode 0600; give it the permissions of an ordinary new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, static_cast<mode_t>(0666 & ~mask)) != 0) {
    throw fail("cannot set permissions", errno, true);
  }
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail("write failed", errno, true);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw fail("write failed", errno, false);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    throw fail("cannot rename the temporary file into place", errno, false);
  }
}

void copy_file(const std::string& source, const std::string& destination) {
  std::ifstream in(source, std::ios::binary);
  std::string text;
  if (in) text.assign(std::istreambuf_iterator<char>(in), {});
  if (!in && !in.eof()) {
    throw OutputError(source + ": cannot read (to copy it to " + destination + ")");
  }
  write_file_atomically(destination, text);
}

}  // namespace pmloci::report
