#include "app/cli/on_demand/on_demand_part.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

#include "ballcloth_version.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

// Where a part may be, first found first: beside the program (the build tree), then the folder the
// parts are installed to, relative to the installed program (BALLCLOTH_CLI_PARTS_DIR, from CMake).
std::vector<fs::path> candidates(const std::string& file) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {fs::path(file)};
  const fs::path dir = self.parent_path();
  return {dir / file, (dir / BALLCLOTH_CLI_PARTS_DIR / file).lexically_normal()};
}

PartLoad open(const std::string& name) {
  const std::string file = "ballcloth-cli-" + name + ".so";
  const std::string entry = "ballcloth_cli_" + name + "_part";
  std::string tried;
  std::string why;
  for (const fs::path& path : candidates(file)) {
    tried += (tried.empty() ? "" : ", ") + path.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    // RTLD_LOCAL: the part's copies of the layers' code stay its own. It is never closed: what
    // it returned (error strings, tables) lives as long as the process.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      why = dlerror();
      continue;
    }
    using Entry = const PartHeader* (*)();
    const auto get = reinterpret_cast<Entry>(dlsym(handle, entry.c_str()));
    if (get == nullptr) {
      why = path.string() + " has no " + entry;
      continue;
    }
    const PartHeader* table = get();
    if (table == nullptr || table->version == nullptr ||
        std::strcmp(table->version, kVersion) != 0) {
      why = path.string() + " is from ballcloth " +
            (table && table->version ? table->version : "(unknown)") + ", this program from " +
            kVersion;
      continue;
    }
    return {table, {}};
  }
  return {nullptr, "ballcloth-cli cannot load its " + name + " part " + file + " (looked in " +
                       tried + ")" + (why.empty() ? std::string() : ": " + why) +
                       "; reinstall ballcloth or rebuild the ballcloth-cli target"};
}

}  // namespace

PartLoad loadPart(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, PartLoad> loaded;
  const std::lock_guard lock(mutex);
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, open(name)).first;
  return it->second;
}

}  // namespace ballcloth::cli
