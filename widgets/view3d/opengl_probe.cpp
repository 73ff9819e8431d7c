#include "widgets/view3d/opengl_probe.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <cstdlib>
#include <memory>

namespace ballcloth::widgets {

OpenGlProbe probeOpenGl(const char* displayName) {
  OpenGlProbe probe;
  const char* name = displayName != nullptr ? displayName : std::getenv("DISPLAY");
  probe.display = name != nullptr ? name : "";
  if (probe.display.empty()) {
    probe.problem = OpenGlProblem::kNoDisplay;
    return probe;
  }
  const std::unique_ptr<Display, int (*)(Display*)> x(XOpenDisplay(probe.display.c_str()),
                                                      XCloseDisplay);
  if (!x) {
    probe.problem = OpenGlProblem::kNoDisplay;
    return probe;
  }
  int errorBase = 0;
  int eventBase = 0;
  if (glXQueryExtension(x.get(), &errorBase, &eventBase) == False) {
    probe.problem = OpenGlProblem::kNoGlx;
    return probe;
  }
  const int attributes[] = {GLX_DRAWABLE_TYPE,
                            GLX_WINDOW_BIT,
                            GLX_RENDER_TYPE,
                            GLX_RGBA_BIT,
                            GLX_RED_SIZE,
                            1,
                            GLX_GREEN_SIZE,
                            1,
                            GLX_BLUE_SIZE,
                            1,
                            GLX_DEPTH_SIZE,
                            1,
                            None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(x.get(), DefaultScreen(x.get()), attributes, &count);
  if (configs != nullptr) XFree(configs);
  if (configs == nullptr || count == 0) probe.problem = OpenGlProblem::kNoGlConfig;
  return probe;
}

}  // namespace ballcloth::widgets
