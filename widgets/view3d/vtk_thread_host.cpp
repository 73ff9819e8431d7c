#include "widgets/view3d/vtk_thread_host.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/view3d/vtk_mouse_bridge.h"

namespace ballcloth::widgets {

namespace {

using Clock = std::chrono::steady_clock;

// How long grabFramebuffer() and runSync() wait for the render thread before giving up.
constexpr auto kAnswerTimeout = std::chrono::seconds(10);
// Scheduling niceness of the render thread, inherited by the rasteriser threads software OpenGL
// starts from it: the UI thread (nice 0) gets about three times their share of a busy CPU.
constexpr int kRenderNice = 5;

void lowerThisThreadsPriority() {
  // Linux keeps niceness per thread; threads created from this one inherit it.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kRenderNice);
}

}  // namespace

VtkThreadHost::VtkThreadHost(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  thread_ = std::thread([this] { renderLoop(); });
}

VtkThreadHost::~VtkThreadHost() { stopRendering(); }

void VtkThreadHost::stopRendering() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void VtkThreadHost::renderLoop() {
  lowerThisThreadsPriority();
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);
  window_->SetSize(300, 300);  // until the widget posts its size
  // Every posted change ends in a frame, so the interactor's own render requests need no action.
  mouse_ = std::make_unique<VtkMouseBridge>(window_, [] {});

  Clock::time_point lastStart = Clock::now() - std::chrono::hours(1);
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
    if (stopping_) break;
    // Pace the frames; changes that arrive meanwhile join this frame.
    const auto next =
        lastStart + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(minFrameIntervalS_));
    if (wake_.wait_until(lock, next, [&] { return stopping_; })) break;

    std::deque<Task> tasks;
    tasks.swap(tasks_);
    const std::uint64_t seq = postedSeq_;
    const bool render = visible_ || forceFrame_;
    forceFrame_ = false;
    lock.unlock();

    lastStart = Clock::now();
    for (Task& t : tasks) t.fn();  // runSync's tasks wake their caller themselves
    if (!render) {
      lock.lock();
      continue;
    }
    renderFrame();
    lastFrameMs_ = std::chrono::duration<double, std::milli>(Clock::now() - lastStart).count();
    ++framesRendered_;

    lock.lock();
    renderedSeq_ = seq;
    rendered_.notify_all();
    // Ask the UI thread to paint the new image; queued, so this never waits for it.
    QMetaObject::invokeMethod(this, [this] { update(); }, Qt::QueuedConnection);
  }
  lock.unlock();

  // Release every OpenGL resource on the thread whose context holds them.
  mouse_.reset();
  window_->Finalize();
  window_ = nullptr;
  {
    std::lock_guard done(mutex_);
    stopped_ = true;
    tasks_.clear();
  }
  rendered_.notify_all();
}

void VtkThreadHost::renderFrame() {
  window_->Render();
  const int* size = window_->GetSize();
  const int w = size[0];
  const int h = size[1];
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  QImage image;
  QString error;
  if (w > 0 && h > 0 && window_->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels) == VTK_OK &&
      pixels->GetNumberOfValues() == static_cast<vtkIdType>(4) * w * h) {
    // VTK's rows run bottom-up; RGBX ignores the alpha VTK leaves in the background. mirrored()
    // copies out of VTK's buffer; RGB32 is what the raster paint engine draws without converting.
    image = QImage(pixels->GetPointer(0), w, h, 4 * w, QImage::Format_RGBX8888)
                .mirrored()
                .convertToFormat(QImage::Format_RGB32);
  } else {
    error = tr("The 3-D view cannot read back its image (no OpenGL?).");
  }
  std::lock_guard lock(mutex_);
  if (!image.isNull()) image_ = std::move(image);
  error_ = error;
}

void VtkThreadHost::post(std::function<void()> fn, const std::string& key) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    ++postedSeq_;
    auto same = key.empty() ? tasks_.end()
                            : std::find_if(tasks_.begin(), tasks_.end(),
                                           [&](const Task& t) { return t.key == key; });
    if (same != tasks_.end()) {
      same->fn = std::move(fn);
    } else {
      tasks_.push_back({key, std::move(fn)});
    }
  }
  wake_.notify_all();
}

void VtkThreadHost::runSync(const std::function<void()>& fn) {
  // Shared with the task, which may outlive a timed-out wait.
  struct State {
    std::function<void()> fn;
    bool done = false;
  };
  auto state = std::make_shared<State>();
  state->fn = fn;
  post([this, state] {
    state->fn();
    {
      std::lock_guard lock(mutex_);
      state->done = true;
    }
    rendered_.notify_all();
  });
  std::unique_lock lock(mutex_);
  rendered_.wait_for(lock, kAnswerTimeout, [&] { return state->done || stopped_; });
}

void VtkThreadHost::requestFrame() {
  post([] {}, "frame");
}

void VtkThreadHost::addRenderer(vtkRenderer* renderer) {
  vtkSmartPointer<vtkRenderer> keep(renderer);
  post([this, keep] {
    if (keep->GetLayer() >= window_->GetNumberOfLayers()) {
      window_->SetNumberOfLayers(keep->GetLayer() + 1);
    }
    window_->AddRenderer(keep);
  });
}

QSize VtkThreadHost::renderSize() const {
  const qreal px = pixelsPerPoint();
  return {std::max(1, static_cast<int>(width() * px)), std::max(1, static_cast<int>(height() * px))};
}

void VtkThreadHost::postSize() {
  const QSize s = renderSize();
  post(
      [this, s] {
        window_->SetSize(s.width(), s.height());
        mouse_->setSize(s.width(), s.height());
      },
      "size");
}

void VtkThreadHost::setRenderScale(double scale) {
  renderScale_ = std::clamp(scale, 0.25, 1.0);
  postSize();
}

void VtkThreadHost::setMaxFps(double fps) {
  std::lock_guard lock(mutex_);
  minFrameIntervalS_ = 1.0 / std::clamp(fps, 1.0, 240.0);
}

double VtkThreadHost::maxFps() const {
  std::lock_guard lock(mutex_);
  return 1.0 / minFrameIntervalS_;
}

QImage VtkThreadHost::grabFramebuffer() {
  {
    std::lock_guard lock(mutex_);
    forceFrame_ = true;
  }
  requestFrame();
  QImage image;
  {
    std::unique_lock lock(mutex_);
    if (stopping_) return {};
    const std::uint64_t want = postedSeq_;
    if (!rendered_.wait_for(lock, kAnswerTimeout,
                            [&] { return renderedSeq_ >= want || stopped_; }) ||
        renderedSeq_ < want) {
      if (error_.isEmpty()) error_ = tr("The 3-D view did not render within 10 s.");
      return {};
    }
    image = image_;
  }
  const qreal dpr = devicePixelRatioF();
  const QSize full(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  if (!image.isNull() && image.size() != full) {
    image = image.scaled(full, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  return image;
}

QString VtkThreadHost::renderError() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void VtkThreadHost::paintEvent(QPaintEvent*) {
  QImage image;
  {
    std::lock_guard lock(mutex_);
    image = image_;  // shares the pixels; the render thread only ever replaces image_
  }
  QPainter p(this);
  if (image.isNull()) {
    p.fillRect(rect(), QColor(0x14, 0x16, 0x1a));
    return;
  }
  p.setRenderHint(QPainter::SmoothPixmapTransform, image.size() != size() * devicePixelRatioF());
  p.drawImage(rect(), image);
  const std::uint64_t frame = framesRendered_.load();
  if (frame != shownFrame_) {
    shownFrame_ = frame;
    emit frameShown();
  }
}

void VtkThreadHost::resizeEvent(QResizeEvent*) { postSize(); }

void VtkThreadHost::showEvent(QShowEvent*) {
  {
    std::lock_guard lock(mutex_);
    visible_ = true;
  }
  requestFrame();
}

void VtkThreadHost::hideEvent(QHideEvent*) {
  std::lock_guard lock(mutex_);
  visible_ = false;
}

void VtkThreadHost::postPointer(const PointerInput& input) {
  post([this, input] { mouse_->apply(input); });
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
