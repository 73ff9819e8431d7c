// A part of ballcloth-cli loaded the first time a command needs it, so that starting the program
// loads only the shared libraries every command needs (docs/architecture.md, "Parts loaded on
// demand"). A part is a shared object, ballcloth-cli-<name>.so, beside the program (the build
// tree) or in the folder it is installed to; it exports one C function, ballcloth_cli_<name>_part,
// that returns its table of functions. The table begins with the version of ballcloth it was
// built from, and a part of another version is refused rather than called.
#pragma once

#include <string>

namespace ballcloth::cli {

// What every part's table begins with.
struct PartHeader {
  const char* version;  // ballcloth's kVersion when the part was built
};

struct PartLoad {
  const PartHeader* table = nullptr;  // null when the part could not be loaded
  std::string error;  // why not: where it was looked for and what the dynamic loader said
};

// Loads ballcloth-cli-<name>.so and looks up its table; the same part is loaded once per process.
PartLoad loadPart(const std::string& name);

// The part's table as Table (a struct that begins with a PartHeader), loaded once per process.
template <class Table>
struct Part {
  const Table* table = nullptr;
  std::string error;
};
template <class Table>
Part<Table> part(const std::string& name) {
  const PartLoad load = loadPart(name);
  return {reinterpret_cast<const Table*>(load.table), load.error};
}

}  // namespace ballcloth::cli
