// What a VtkThreadHost renders: the layered renderers of one VTK scene. The host owns the scene it
// is given, adds these renderers on its render thread, and destroys the scene only after that
// thread has stopped, so nothing running there can outlive what it touches.
#pragma once

#include <vector>

class vtkRenderer;

namespace ballcloth::widgets {

class RenderScene {
 public:
  virtual ~RenderScene() = default;
  // In drawing order; each renderer's layer says where it goes in the render window.
  virtual std::vector<vtkRenderer*> renderers() const = 0;
};

}  // namespace ballcloth::widgets
