// Waits until the X display the GUI tests will use accepts a connection. An X server that resets
// when its last client disconnects (Xvfb's default) refuses connections for a moment afterwards,
// and GUI test processes connect one right after another; without this wait the next QApplication
// aborts with "could not connect to display". Does nothing when no X display is named or Qt is told
// to use another platform.
#pragma once

#include <chrono>
#include <string>

namespace ballcloth::test_support {

// True when the display is usable (or none is needed); false, with `why` set, after `timeout`.
bool waitForDisplay(std::chrono::milliseconds timeout, std::string* why);

// True when the command line only asks GoogleTest for the list of tests, as ctest's test discovery
// does for every suite, whatever labels it will run: that needs neither a display nor a
// QApplication, so a machine without X can list the GUI suites and run the others.
bool onlyListsTests(int argc, char** argv);

}  // namespace ballcloth::test_support
