// Hosts a VTK scene in a plain (raster) QWidget and renders it on a thread of its own, so that no
// render ever runs on the UI thread. VTK draws into its own offscreen render window, created on the
// render thread; each frame is read back into a QImage that paintEvent() only copies to the screen.
//
// Why not a QOpenGLWidget: a window holding any QOpenGLWidget is composited through OpenGL on every
// repaint of any widget in it, and the render itself runs inside paintGL() on the UI thread. With
// software OpenGL (Xvfb, llvmpipe, remote desktops) that held the UI thread for 50-180 ms at a
// time. Here the UI thread spends ~1 ms per frame, and the render thread (with Mesa's rasteriser
// threads it starts) runs at a lower scheduling priority, so plots and input come first when the
// CPU is short.
//
// While the widget is hidden (another tab, a minimised window) changes are applied but nothing is
// rendered; showing it renders the newest state.
//
// Without OpenGL (no X display, as on Qt's offscreen platform without DISPLAY, or no GLX: see
// opengl_probe.h) the render thread stops before VTK would abort the process: the widget paints
// renderError(), which says why, in place of the picture, posted changes are dropped, runSync()
// answers empty and grabFramebuffer() returns a null image at once. The rest of a window works.
//
// Threading contract: the host owns the scene a subclass hands it (adoptScene) and everything in it
// belongs to the render thread from then on. Change it only inside functions given to post() or
// runSync(), which run on the render thread, in the order posted, before the next frame. Those
// functions must own what they touch (the scene pointer and copies, not the subclass's members):
// the host's destructor stops the render thread before it destroys the scene, and by then the
// subclass part of the object is already gone.
//
// The render state (thread, locks, VTK window) lives in the .cpp, so including this header costs
// an includer neither VTK nor <thread>.
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace ballcloth::widgets {

class RenderScene;
struct OpenGlProbe;
struct PointerInput;

class VtkThreadHost : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kDefaultMaxFps = 40.0;
  static constexpr std::chrono::milliseconds kDefaultAnswerTimeout{10'000};

  explicit VtkThreadHost(QWidget* parent = nullptr);
  // Stops the render thread, then destroys the scene; needs nothing from a subclass.
  ~VtkThreadHost() override;

  // Milliseconds of the last frame on the render thread: applying the posted changes, VTK's
  // Render() and the read-back.
  double lastFrameMs() const;
  // Frames rendered so far.
  std::uint64_t framesRendered() const;

  // VTK renders at this fraction of the widget's pixel size (0.25..1) and paintEvent() scales the
  // image up. With software OpenGL fragment shading dominates, and 0.5 shades a quarter of the pixels.
  void setRenderScale(double scale);
  double renderScale() const;
  QSize renderSize() const;
  // Frames start at most this often (1..240); changes arriving faster are merged into one frame.
  void setMaxFps(double fps);
  double maxFps() const;
  // How long grabFramebuffer() and runSync() wait for the render thread before they give up
  // (kDefaultAnswerTimeout unless set; at least 1 ms).
  void setAnswerTimeout(std::chrono::milliseconds timeout);

  // Waits until a frame shows every change posted so far, and returns it at the widget's size in
  // device pixels. Null if the render thread cannot render (no OpenGL) within the answer timeout.
  QImage grabFramebuffer();
  // Why rendering failed (no OpenGL here, a read-back that failed), empty while it works.
  QString renderError() const;

 signals:
  // A new frame was put on screen (after paintEvent drew it).
  void frameShown();

 protected:
  // Takes the scene over and adds its renderers on the render thread. The returned pointer stays
  // valid inside posted functions until the host is destroyed. Once per host (std::logic_error on
  // a second scene; std::invalid_argument for none).
  template <typename Scene>
  Scene* adoptScene(std::unique_ptr<Scene> scene) {
    Scene* raw = scene.get();
    adopt(std::move(scene));
    return raw;
  }
  // Runs fn on the render thread before the next frame. A non-empty key replaces a change with the
  // same key still waiting (e.g. the newest ball orientation replaces an older one); an empty key
  // always queues (mouse input, which must all arrive).
  void post(std::function<void()> fn, const std::string& key = {});
  // Runs fn on the render thread after everything posted before, waits for it and returns its
  // result: std::optional of it, or for a void fn a bool, empty/false when the render thread has
  // stopped or did not get to fn within the answer timeout. fn is moved into the task, which may
  // still run after a timed-out call has returned: it must capture by value, never the caller's
  // locals by reference. Its result travels back in state the task shares with this call.
  template <typename F>
  auto runSync(F fn);
  // Stops the render thread and releases VTK's OpenGL resources on it; later posts are dropped.
  // The destructor does this itself.
  void stopRendering();
  // Asks the render thread for a frame even if nothing changed.
  void requestFrame();

  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Shared;

  // What renderError() says when probe found no OpenGL.
  static QString noOpenGlText(const OpenGlProbe& probe);
  void adopt(std::unique_ptr<RenderScene> scene);
  // Posts task and waits until it has run; false on timeout or when the render thread stopped.
  bool runAndWait(std::function<void()> task);
  void renderLoop();
  void renderFrame();
  void postPointer(const PointerInput& input);
  void postSize();
  double pixelsPerPoint() const { return devicePixelRatioF() * renderScale_; }

  std::unique_ptr<Shared> d_;  // render-thread and shared state
  std::unique_ptr<RenderScene> scene_;
  // UI-thread state.
  double renderScale_ = 1.0;
  std::uint64_t shownFrame_ = 0;
};

template <typename F>
auto VtkThreadHost::runSync(F fn) {
  using Result = std::invoke_result_t<F&>;
  if constexpr (std::is_void_v<Result>) {
    return runAndWait(std::function<void()>(std::move(fn)));
  } else {
    auto answer = std::make_shared<std::optional<Result>>();
    const bool done = runAndWait([fn = std::move(fn), answer]() mutable { answer->emplace(fn()); });
    // Read only once the task has finished with it: after a timeout a late task may still write.
    return done ? std::move(*answer) : std::optional<Result>();
  }
}

}  // namespace ballcloth::widgets
