// Whether VTK can get an OpenGL context on this machine, asked before VTK tries. VTK's X render
// window (the only one Debian's VTK 9.1 has: no EGL, no OSMesa) aborts the whole process when
// there is no X server to connect to or the server offers no GLX configuration it can render
// with, which is what Qt's offscreen platform without DISPLAY, or an X server without GLX, gives.
// The probe opens its own connection, asks for an RGBA window configuration with a depth buffer
// (what VTK's offscreen window asks for) and closes the connection again.
#pragma once

#include <string>

namespace ballcloth::widgets {

enum class OpenGlProblem {
  kNone,        // VTK can render here
  kNoDisplay,   // no X server at the display name (DISPLAY unset, or nothing listens there)
  kNoGlx,       // the X server has no GLX extension
  kNoGlConfig,  // GLX offers no configuration VTK can render with
};

struct OpenGlProbe {
  OpenGlProblem problem = OpenGlProblem::kNone;
  std::string display;  // the display name asked for, empty when DISPLAY was unset
};

// displayName: an X display ("host:0"), or nullptr for $DISPLAY. Thread-safe; costs one X
// connection (a few ms).
OpenGlProbe probeOpenGl(const char* displayName = nullptr);

}  // namespace ballcloth::widgets
