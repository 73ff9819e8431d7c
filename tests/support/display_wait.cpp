#include "tests/support/display_wait.h"

#include <xcb/xcb.h>

#include <cstdlib>
#include <string_view>
#include <thread>

namespace ballcloth::test_support {

bool waitForDisplay(std::chrono::milliseconds timeout, std::string* why) {
  const char* display = std::getenv("DISPLAY");
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (display == nullptr || *display == '\0' ||
      (platform != nullptr && std::string_view(platform).rfind("xcb", 0) != 0 && *platform != '\0')) {
    return true;
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int error = 0;
  while (true) {
    xcb_connection_t* connection = xcb_connect(display, nullptr);
    error = xcb_connection_has_error(connection);
    xcb_disconnect(connection);
    if (error == 0) {
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (why != nullptr) {
    *why = "X display " + std::string(display) + " refused every connection for " +
           std::to_string(timeout.count()) + " ms (xcb error " + std::to_string(error) + ")";
  }
  return false;
}

bool onlyListsTests(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--gtest_list_tests") return true;
  }
  return false;
}

}  // namespace ballcloth::test_support
