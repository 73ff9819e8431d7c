// libFuzzer target for session.json (device/recording/session_manifest.h): any text must be either
// refused with a message or read as a manifest that survives a write/read round trip unchanged
// (apart from the schema version, which is always written as the current one). Traps otherwise.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "device/recording/session_manifest.h"

using namespace ballcloth::device;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ManifestRead read = parseManifest(text);
  if (!read.manifest) {
    if (read.error.empty()) __builtin_trap();
    return 0;
  }
  const ManifestRead again = manifestFromJson(toJson(*read.manifest));
  if (!again.manifest) __builtin_trap();
  SessionManifest back = *again.manifest;
  if (back.schemaVersion != kSessionSchemaVersion) __builtin_trap();
  back.schemaVersion = read.manifest->schemaVersion;
  if (!(back == *read.manifest)) __builtin_trap();
  return 0;
}
