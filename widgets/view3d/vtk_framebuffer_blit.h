// Copies the image VTK rendered into a given draw framebuffer (used by VtkHost::paintGL). Kept in
// its own file because it needs GL names from vtk_glew.h, which cannot share a translation unit
// with Qt's OpenGL headers (each refuses the other's gl.h).
#pragma once

class vtkOpenGLRenderWindow;

namespace ballcloth::widgets {

// Scales VTK's image (the window's size) to width x height, linearly filtered when they differ.
void blitToFramebuffer(vtkOpenGLRenderWindow* window, unsigned int framebufferId, int width,
                       int height);

}  // namespace ballcloth::widgets
