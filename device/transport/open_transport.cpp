#include "device/transport/open_transport.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>

#include "device/transport/pty_transport.h"
#include "device/transport/serial_port_transport.h"

namespace ballcloth::device {
namespace {

// Linux gives Unix98 pty slaves the character-device majors 136..143.
constexpr unsigned kPtySlaveMajorFirst = 136;
constexpr unsigned kPtySlaveMajorLast = 143;

}  // namespace

bool isPseudoTerminal(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path resolved = std::filesystem::canonical(path, ec);
  if (ec) return false;
  if (resolved.string().rfind("/dev/pts/", 0) == 0) return true;
  struct stat st {};
  if (::stat(resolved.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) return false;
  const unsigned major = ::major(st.st_rdev);
  return major >= kPtySlaveMajorFirst && major <= kPtySlaveMajorLast;
}

std::unique_ptr<Transport> makeTransport(const std::string& path) {
  if (isPseudoTerminal(path)) return std::make_unique<PtyTransport>(path);
  return std::make_unique<SerialPortTransport>(path);
}

}  // namespace ballcloth::device
