#include "tests/device/recording/dev_full_support.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace ballcloth::device {

std::string redirectOpenFileToDevFull(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::canonical(file, ec);
  if (ec) return "cannot resolve " + file.string() + ": " + ec.message();
  int fd = -1;
  for (const auto& entry : fs::directory_iterator("/proc/self/fd", ec)) {
    std::error_code linkEc;
    const fs::path link = fs::read_symlink(entry.path(), linkEc);
    if (!linkEc && link == target) {
      fd = std::stoi(entry.path().filename().string());
      break;
    }
  }
  if (fd < 0) return file.string() + " is not open in this process";
  const int full = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (full < 0) return std::string("cannot open /dev/full: ") + std::strerror(errno);
  const bool ok = ::dup2(full, fd) == fd;
  const int dupErrno = errno;
  ::close(full);
  return ok ? std::string() : std::string("dup2 failed: ") + std::strerror(dupErrno);
}

}  // namespace ballcloth::device
