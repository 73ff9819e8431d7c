// Hosts a VTK scene in a plain (raster) QWidget and renders it on a thread of its own, so that no
// render ever runs on the UI thread. VTK draws into its own offscreen render window, created on the
// render thread; each frame is read back into a QImage that paintEvent() only copies to the screen.
//
// Why not a QOpenGLWidget (VtkHost): a window holding any QOpenGLWidget is composited through
// OpenGL on every repaint of any widget in it, and the render itself runs inside paintGL() on the UI
// thread. With software OpenGL (Xvfb, llvmpipe, remote desktops) that held the UI thread for
// 50-180 ms at a time. Here the UI thread spends ~1 ms per frame, and the render thread (with
// Mesa's rasteriser threads it starts) runs at a lower scheduling priority, so plots and input come
// first when the CPU is short.
//
// While the widget is hidden (another tab, a minimised window) changes are applied but nothing is
// rendered; showing it renders the newest state.
//
// Threading contract: the VTK objects a subclass hands over (renderers, actors, data) belong to the
// render thread from then on. Change them only inside functions given to post() or runSync(), which
// run on the render thread, in the order posted, before the next frame.
#pragma once

#include <QImage>
#include <QWidget>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vtkSmartPointer.h>

class vtkRenderWindow;
class vtkRenderer;

namespace ballcloth::widgets {

class VtkMouseBridge;
struct PointerInput;

class VtkThreadHost : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kDefaultMaxFps = 40.0;

  explicit VtkThreadHost(QWidget* parent = nullptr);
  ~VtkThreadHost() override;

  // Milliseconds of the last frame on the render thread: applying the posted changes, VTK's
  // Render() and the read-back.
  double lastFrameMs() const { return lastFrameMs_.load(); }
  // Frames rendered so far.
  std::uint64_t framesRendered() const { return framesRendered_.load(); }

  // VTK renders at this fraction of the widget's pixel size (0.25..1) and paintEvent() scales the
  // image up. With software OpenGL fragment shading dominates, and 0.5 shades a quarter of the pixels.
  void setRenderScale(double scale);
  double renderScale() const { return renderScale_; }
  QSize renderSize() const;
  // Frames start at most this often (1..240); changes arriving faster are merged into one frame.
  void setMaxFps(double fps);
  double maxFps() const;

  // Waits until a frame shows every change posted so far, and returns it at the widget's size in
  // device pixels. Null if the render thread cannot render (no OpenGL) within a few seconds.
  QImage grabFramebuffer();
  // Why rendering failed, empty while it works.
  QString renderError() const;

 signals:
  // A new frame was put on screen (after paintEvent drew it).
  void frameShown();

 protected:
  // Adds a renderer to the render window, on the render thread.
  void addRenderer(vtkRenderer* renderer);
  // Runs fn on the render thread before the next frame. A non-empty key replaces a change with the
  // same key still waiting (e.g. the newest ball orientation replaces an older one); an empty key
  // always queues (mouse input, which must all arrive).
  void post(std::function<void()> fn, const std::string& key = {});
  // Runs fn on the render thread after everything posted before, and waits for it.
  void runSync(const std::function<void()>& fn);
  // Stops the render thread and releases VTK's OpenGL resources on it. A subclass owning VTK
  // objects calls this first in its destructor; later posts are dropped.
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
  struct Task {
    std::string key;
    std::function<void()> fn;
  };

  void renderLoop();
  void renderFrame();
  void postPointer(const PointerInput& input);
  void postSize();
  double pixelsPerPoint() const { return devicePixelRatioF() * renderScale_; }

  // Render-thread state.
  vtkSmartPointer<vtkRenderWindow> window_;
  std::unique_ptr<VtkMouseBridge> mouse_;

  // Shared state, guarded by mutex_.
  mutable std::mutex mutex_;
  std::condition_variable wake_;      // the render thread waits for work
  std::condition_variable rendered_;  // grabFramebuffer/runSync wait for progress
  std::deque<Task> tasks_;
  std::uint64_t postedSeq_ = 0;    // changes posted so far
  std::uint64_t renderedSeq_ = 0;  // changes shown by the newest image
  bool stopping_ = false;
  bool visible_ = false;     // a hidden view applies changes but renders nothing
  bool forceFrame_ = false;  // grabFramebuffer() renders even a hidden view
  bool stopped_ = false;
  double minFrameIntervalS_ = 1.0 / kDefaultMaxFps;
  QImage image_;  // newest frame, render pixels, RGB32
  QString error_;

  // UI-thread state.
  double renderScale_ = 1.0;
  std::uint64_t shownFrame_ = 0;

  std::atomic<double> lastFrameMs_{0.0};
  std::atomic<std::uint64_t> framesRendered_{0};
  std::thread thread_;
};

}  // namespace ballcloth::widgets
