#include "device/recording/replace_file.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace ballcloth::device {

std::string replaceFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write " + tmp + ": check that the folder exists and is writable";
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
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
