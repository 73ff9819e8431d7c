// vtk_glew.h first: it must define the GL names before any other GL header is seen.
#include <vtk_glew.h>

#include "widgets/view3d/vtk_framebuffer_blit.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

namespace ballcloth::widgets {

void blitToFramebuffer(vtkOpenGLRenderWindow* window, unsigned int framebufferId, int width,
                       int height) {
  const int* size = window->GetSize();
  vtkOpenGLState* state = window->GetState();
  // Through VTK's state cache, so VTK's idea of the bound framebuffer stays true afterwards.
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebufferId);
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglScissor(0, 0, width, height);
  const bool same = size[0] == width && size[1] == height;
  window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, width, height,
                                 GL_COLOR_BUFFER_BIT, same ? GL_NEAREST : GL_LINEAR);
  state->PopFramebufferBindings();
}

}  // namespace ballcloth::widgets
