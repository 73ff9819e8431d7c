#include "widgets/view3d/vtk_thread_host.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "widgets/view3d/opengl_probe.h"
#include "widgets/view3d/render_scene.h"
#include "widgets/view3d/vtk_mouse_bridge.h"

namespace ballcloth::widgets {

namespace {

using Clock = std::chrono::steady_clock;

// Scheduling niceness of the render thread, inherited by the rasteriser threads software OpenGL
// starts from it: the UI thread (nice 0) gets about three times their share of a busy CPU.
constexpr int kRenderNice = 5;

void lowerThisThreadsPriority() {
  // Linux keeps niceness per thread; threads created from this one inherit it.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kRenderNice);
}

struct Task {
  std::string key;
  std::function<void()> fn;
};

}  // namespace

struct VtkThreadHost::Shared {
  // Render-thread state.
  vtkSmartPointer<vtkRenderWindow> window;
  std::unique_ptr<VtkMouseBridge> mouse;

  // Guarded by mutex.
  mutable std::mutex mutex;
  std::condition_variable wake;      // the render thread waits for work
  std::condition_variable rendered;  // grabFramebuffer/runSync wait for progress
  std::deque<Task> tasks;
  std::uint64_t postedSeq = 0;    // changes posted so far
  std::uint64_t renderedSeq = 0;  // changes shown by the newest image
  bool stopping = false;
  bool visible = false;     // a hidden view applies changes but renders nothing
  bool forceFrame = false;  // grabFramebuffer() renders even a hidden view
  bool stopped = false;
  double minFrameIntervalS = 1.0 / kDefaultMaxFps;
  std::chrono::milliseconds answerTimeout = kDefaultAnswerTimeout;
  QImage image;  // newest frame, render pixels, RGB32
  QString error;

  std::atomic<double> lastFrameMs{0.0};
  std::atomic<std::uint64_t> framesRendered{0};
  std::thread thread;
};

VtkThreadHost::VtkThreadHost(QWidget* parent) : QWidget(parent), d_(std::make_unique<Shared>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  d_->thread = std::thread([this] { renderLoop(); });
}

VtkThreadHost::~VtkThreadHost() {
  // The thread first: once it has stopped nothing can run on the scene, which goes next.
  stopRendering();
  scene_.reset();
}

void VtkThreadHost::stopRendering() {
  {
    std::lock_guard lock(d_->mutex);
    d_->stopping = true;
  }
  d_->wake.notify_all();
  if (d_->thread.joinable()) d_->thread.join();
}

void VtkThreadHost::adopt(std::unique_ptr<RenderScene> scene) {
  if (!scene) throw std::invalid_argument("VtkThreadHost: no scene to adopt");
  if (scene_) throw std::logic_error("VtkThreadHost: a host renders one scene only");
  for (vtkRenderer* r : scene->renderers()) {
    vtkSmartPointer<vtkRenderer> keep(r);
    post([d = d_.get(), keep] {
      if (keep->GetLayer() >= d->window->GetNumberOfLayers()) {
        d->window->SetNumberOfLayers(keep->GetLayer() + 1);
      }
      d->window->AddRenderer(keep);
    });
  }
  scene_ = std::move(scene);
}

QString VtkThreadHost::noOpenGlText(const OpenGlProbe& probe) {
  const QString display = QString::fromStdString(probe.display);
  switch (probe.problem) {
    case OpenGlProblem::kNone:
      break;
    case OpenGlProblem::kNoDisplay:
      return display.isEmpty()
                 ? tr("No 3-D view: it needs OpenGL, and without an X display (DISPLAY is not "
                      "set) there is none. Everything else works.")
                 : tr("No 3-D view: it needs OpenGL, and the X display %1 does not answer. "
                      "Everything else works.")
                       .arg(display);
    case OpenGlProblem::kNoGlx:
      return tr("No 3-D view: the X display %1 offers no OpenGL (GLX). Everything else works.")
          .arg(display);
    case OpenGlProblem::kNoGlConfig:
      return tr("No 3-D view: the X display %1 has no OpenGL configuration the view can draw "
                "with. Everything else works.")
          .arg(display);
  }
  return {};
}

void VtkThreadHost::renderLoop() {
  Shared& d = *d_;
  lowerThisThreadsPriority();
  // VTK's X render window aborts the process where it cannot get a context: ask first, and
  // without OpenGL stop here, leaving the message in the view's place.
  if (const OpenGlProbe probe = probeOpenGl(); probe.problem != OpenGlProblem::kNone) {
    std::deque<Task> dropped;
    {
      std::lock_guard lock(d.mutex);
      d.error = noOpenGlText(probe);
      d.stopped = true;
      dropped.swap(d.tasks);
    }
    d.rendered.notify_all();
    dropped.clear();
    QMetaObject::invokeMethod(
        this, [this] { update(); }, Qt::QueuedConnection);
    return;
  }
  d.window = vtkSmartPointer<vtkRenderWindow>::New();
  d.window->SetOffScreenRendering(1);
  d.window->SetMultiSamples(0);
  d.window->SetSize(300, 300);  // until the widget posts its size
  // Every posted change ends in a frame, so the interactor's own render requests need no action.
  d.mouse = std::make_unique<VtkMouseBridge>(d.window, [] {});

  Clock::time_point lastStart = Clock::now() - std::chrono::hours(1);
  std::unique_lock lock(d.mutex);
  while (true) {
    d.wake.wait(lock, [&] { return d.stopping || !d.tasks.empty(); });
    if (d.stopping) break;
    // Pace the frames; changes that arrive meanwhile join this frame.
    const auto next =
        lastStart + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(d.minFrameIntervalS));
    if (d.wake.wait_until(lock, next, [&] { return d.stopping; })) break;

    std::deque<Task> tasks;
    tasks.swap(d.tasks);
    const std::uint64_t seq = d.postedSeq;
    const bool render = d.visible || d.forceFrame;
    d.forceFrame = false;
    lock.unlock();

    lastStart = Clock::now();
    for (Task& t : tasks) t.fn();  // runSync's tasks wake their caller themselves
    tasks.clear();  // a timed-out runSync's state goes with its task, here, off the lock
    if (!render) {
      lock.lock();
      continue;
    }
    renderFrame();
    d.lastFrameMs = std::chrono::duration<double, std::milli>(Clock::now() - lastStart).count();
    ++d.framesRendered;

    lock.lock();
    d.renderedSeq = seq;
    d.rendered.notify_all();
    // Ask the UI thread to paint the new image; queued, so this never waits for it.
    QMetaObject::invokeMethod(this, [this] { update(); }, Qt::QueuedConnection);
  }
  // Tasks not run yet are dropped with whatever they hold.
  std::deque<Task> dropped;
  dropped.swap(d.tasks);
  lock.unlock();
  dropped.clear();

  // Release every OpenGL resource on the thread whose context holds them.
  d.mouse.reset();
  d.window->Finalize();
  d.window = nullptr;
  {
    std::lock_guard done(d.mutex);
    d.stopped = true;
  }
  d.rendered.notify_all();
}
void VtkThreadHost::renderFrame() {
  d_->window->Render();
  const int* size = d_->window->GetSize();
  const int w = size[0];
  const int h = size[1];
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  QImage image;
  QString error;
  if (w > 0 && h > 0 &&
      d_->window->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels) == VTK_OK &&
      pixels->GetNumberOfValues() == static_cast<vtkIdType>(4) * w * h) {
    // VTK's rows run bottom-up; RGBX ignores the alpha VTK leaves in the background. mirrored()
    // copies out of VTK's buffer; RGB32 is what the raster paint engine draws without converting.
    image = QImage(pixels->GetPointer(0), w, h, 4 * w, QImage::Format_RGBX8888)
                .mirrored()
                .convertToFormat(QImage::Format_RGB32);
  } else {
    error = tr("The 3-D view cannot read back its image (no OpenGL?).");
  }
  std::lock_guard lock(d_->mutex);
  if (!image.isNull()) d_->image = std::move(image);
  d_->error = error;
}

void VtkThreadHost::post(std::function<void()> fn, const std::string& key) {
  {
    std::lock_guard lock(d_->mutex);
    if (d_->stopping || d_->stopped) return;  // nothing would ever run it
    ++d_->postedSeq;
    auto same = key.empty() ? d_->tasks.end()
                            : std::find_if(d_->tasks.begin(), d_->tasks.end(),
                                           [&](const Task& t) { return t.key == key; });
    if (same != d_->tasks.end()) {
      same->fn = std::move(fn);
    } else {
      d_->tasks.push_back({key, std::move(fn)});
    }
  }
  d_->wake.notify_all();
}

bool VtkThreadHost::runAndWait(std::function<void()> task) {
  // Shared with the posted task, which may run after a timed-out wait has returned.
  auto done = std::make_shared<bool>(false);  // guarded by the mutex
  post([d = d_.get(), done, task = std::move(task)] {
    task();
    {
      std::lock_guard lock(d->mutex);
      *done = true;
    }
    d->rendered.notify_all();
  });
  std::unique_lock lock(d_->mutex);
  d_->rendered.wait_for(lock, d_->answerTimeout, [&] { return *done || d_->stopped; });
  return *done;
}

void VtkThreadHost::requestFrame() {
  post([] {}, "frame");
}

double VtkThreadHost::lastFrameMs() const { return d_->lastFrameMs.load(); }

std::uint64_t VtkThreadHost::framesRendered() const { return d_->framesRendered.load(); }

double VtkThreadHost::renderScale() const { return renderScale_; }

QSize VtkThreadHost::renderSize() const {
  const qreal px = pixelsPerPoint();
  return {std::max(1, static_cast<int>(width() * px)), std::max(1, static_cast<int>(height() * px))};
}

void VtkThreadHost::postSize() {
  const QSize s = renderSize();
  post(
      [d = d_.get(), s] {
        d->window->SetSize(s.width(), s.height());
        d->mouse->setSize(s.width(), s.height());
      },
      "size");
}

void VtkThreadHost::setRenderScale(double scale) {
  renderScale_ = std::clamp(scale, 0.25, 1.0);
  postSize();
}

void VtkThreadHost::setMaxFps(double fps) {
  std::lock_guard lock(d_->mutex);
  d_->minFrameIntervalS = 1.0 / std::clamp(fps, 1.0, 240.0);
}

double VtkThreadHost::maxFps() const {
  std::lock_guard lock(d_->mutex);
  return 1.0 / d_->minFrameIntervalS;
}

void VtkThreadHost::setAnswerTimeout(std::chrono::milliseconds timeout) {
  std::lock_guard lock(d_->mutex);
  d_->answerTimeout = std::max(timeout, std::chrono::milliseconds(1));
}

QImage VtkThreadHost::grabFramebuffer() {
  {
    std::lock_guard lock(d_->mutex);
    d_->forceFrame = true;
  }
  requestFrame();
  QImage image;
  {
    std::unique_lock lock(d_->mutex);
    if (d_->stopping) return {};
    const std::uint64_t want = d_->postedSeq;
    if (!d_->rendered.wait_for(lock, d_->answerTimeout,
                               [&] { return d_->renderedSeq >= want || d_->stopped; }) ||
        d_->renderedSeq < want) {
      if (d_->error.isEmpty()) {
        d_->error = d_->answerTimeout == kDefaultAnswerTimeout
                        ? tr("The 3-D view did not render within 10 s.")
                        : tr("The 3-D view did not render within %1 ms.")
                              .arg(static_cast<long long>(d_->answerTimeout.count()));
      }
      return {};
    }
    image = d_->image;
  }
  const qreal dpr = devicePixelRatioF();
  const QSize full(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  if (!image.isNull() && image.size() != full) {
    image = image.scaled(full, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  return image;
}

QString VtkThreadHost::renderError() const {
  std::lock_guard lock(d_->mutex);
  return d_->error;
}

void VtkThreadHost::paintEvent(QPaintEvent*) {
  QImage image;
  {
    std::lock_guard lock(d_->mutex);
    image = d_->image;  // shares the pixels; the render thread only ever replaces the image
  }
  QPainter p(this);
  if (image.isNull()) {
    p.fillRect(rect(), QColor(0x14, 0x16, 0x1a));
    const QString error = renderError();
    if (!error.isEmpty()) {
      // Why there is no picture, where the picture would be.
      p.setPen(QColor(0xd0, 0xd4, 0xda));
      p.drawText(rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap, error);
    }
    return;
  }
  p.setRenderHint(QPainter::SmoothPixmapTransform, image.size() != size() * devicePixelRatioF());
  p.drawImage(rect(), image);
  const std::uint64_t frame = d_->framesRendered.load();
  if (frame != shownFrame_) {
    shownFrame_ = frame;
    emit frameShown();
  }
}

void VtkThreadHost::resizeEvent(QResizeEvent*) { postSize(); }

void VtkThreadHost::showEvent(QShowEvent*) {
  {
    std::lock_guard lock(d_->mutex);
    d_->visible = true;
  }
  requestFrame();
}

void VtkThreadHost::hideEvent(QHideEvent*) {
  std::lock_guard lock(d_->mutex);
  d_->visible = false;
}

void VtkThreadHost::postPointer(const PointerInput& input) {
  post([d = d_.get(), input] { d->mouse->apply(input); });
}

void VtkThreadHost::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  postPointer(pointerInput(*event, PointerInput::Kind::kPress, pixelsPerPoint()));
}

void VtkThreadHost::mouseReleaseEvent(QMouseEvent* event) {
  postPointer(pointerInput(*event, PointerInput::Kind::kRelease, pixelsPerPoint()));
}

void VtkThreadHost::mouseMoveEvent(QMouseEvent* event) {
  postPointer(pointerInput(*event, PointerInput::Kind::kMove, pixelsPerPoint()));
}

void VtkThreadHost::wheelEvent(QWheelEvent* event) {
  postPointer(pointerInput(*event, pixelsPerPoint()));
  event->accept();
}

}  // namespace ballcloth::widgets
