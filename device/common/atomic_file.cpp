#include "device/common/atomic_file.h"

#include <filesystem>
#include <fstream>

namespace ballcloth::device {

std::string writeFileAtomically(const std::string& path, std::string_view text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write " + tmp + ": check that the folder exists and is writable";
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      out.close();
      std::filesystem::remove(tmp, ignored);
      return "writing " + tmp + " failed (disk full?)";
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return "cannot replace " + path + ": " + ec.message();
  }
  return {};
}

}  // namespace ballcloth::device
