// The threaded host's contract: posted changes run on the render thread, in order, off the UI
// thread; keyed changes merge so a slow render never builds a backlog; grabFramebuffer() waits for
// a frame showing everything posted before it; a runSync that gives up leaves the late task nothing
// of its caller's; the host owns its scene and stops its thread before destroying it; stopping
// drops later posts without hanging.
#include "widgets/view3d/vtk_thread_host.h"

#include <gtest/gtest.h>

#include <QTest>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "widgets/view3d/render_scene.h"

namespace ballcloth::widgets {
namespace {

// One renderer whose background the tests set.
class TestScene : public RenderScene {
 public:
  TestScene() : renderer_(vtkSmartPointer<vtkRenderer>::New()) {
    renderer_->SetBackground(0, 0, 0);
  }
  std::vector<vtkRenderer*> renderers() const override { return {renderer_}; }
  vtkSmartPointer<vtkRenderer> renderer_;
};

// Exposes the protected interface a subclass uses. It has no destructor of its own: the host
// must stop its thread and destroy the scene without help.
class TestHost : public VtkThreadHost {
 public:
  TestHost() : scene_(adoptScene(std::make_unique<TestScene>())) {}

  void setBackground(double r, double g, double b, const std::string& key = "background") {
    post([scene = scene_, r, g, b] { scene->renderer_->SetBackground(r, g, b); }, key);
  }
  using VtkThreadHost::adoptScene;
  using VtkThreadHost::post;
  using VtkThreadHost::runSync;
  using VtkThreadHost::stopRendering;

  TestScene* const scene_;
};

class VtkThreadHostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.resize(320, 240);
    host_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&host_));
  }
  TestHost host_;
};

QRgb centre(const QImage& img) { return img.pixel(img.width() / 2, img.height() / 2); }

TEST_F(VtkThreadHostTest, GrabShowsEveryChangePostedBeforeIt) {
  host_.setBackground(1, 0, 0);
  QImage img = host_.grabFramebuffer();
  ASSERT_FALSE(img.isNull()) << host_.renderError().toStdString();
  EXPECT_EQ(img.size(), host_.size() * host_.devicePixelRatio());
  EXPECT_EQ(centre(img), qRgb(255, 0, 0));
  host_.setBackground(0, 0, 1);
  EXPECT_EQ(centre(host_.grabFramebuffer()), qRgb(0, 0, 255));
  EXPECT_TRUE(host_.renderError().isEmpty());
}

TEST_F(VtkThreadHostTest, ChangesRunOnTheRenderThreadInOrder) {
  const std::thread::id ui = std::this_thread::get_id();
  // Written only on the render thread, read once runSync has answered.
  auto order = std::make_shared<std::vector<int>>();
  for (int i = 0; i < 50; ++i) host_.post([order, i] { order->push_back(i); });
  const std::optional<std::thread::id> ran =
      host_.runSync([] { return std::this_thread::get_id(); });
  ASSERT_TRUE(ran.has_value());
  EXPECT_NE(*ran, ui);
  ASSERT_EQ(order->size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ((*order)[i], i);
}

TEST_F(VtkThreadHostTest, PostReturnsWhileTheRenderThreadIsBusy) {
  std::atomic<bool> release{false};
  std::atomic<bool> finished{false};
  host_.post([&] {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    finished = true;
  });
  // The render thread is held inside that change: posting more, and painting, must not wait.
  host_.setBackground(0, 1, 0);
  host_.repaint();
  EXPECT_FALSE(finished);
  release = true;
  EXPECT_EQ(centre(host_.grabFramebuffer()), qRgb(0, 255, 0));
  EXPECT_TRUE(finished);
}

TEST_F(VtkThreadHostTest, KeyedChangesMergeWhileTheRenderThreadIsBusy) {
  std::atomic<bool> release{false};
  host_.post([&] {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  std::atomic<int> applied{0};
  for (int i = 0; i < 1000; ++i) {
    host_.post([&applied] { ++applied; }, "counter");
  }
  host_.post([&applied] { applied += 1000; }, "other");
  release = true;
  ASSERT_TRUE(host_.runSync([] {}));
  // 1000 posts under one key while the thread was held: only the newest ran.
  EXPECT_EQ(applied.load(), 1001);
}

TEST_F(VtkThreadHostTest, RenderScaleShrinksTheRenderButTheImageFillsTheWidget) {
  host_.setRenderScale(0.5);
  EXPECT_EQ(host_.renderSize(), host_.size() * host_.devicePixelRatio() / 2);
  host_.setBackground(1, 1, 0);
  const QImage img = host_.grabFramebuffer();
  EXPECT_EQ(img.size(), host_.size() * host_.devicePixelRatio());
  EXPECT_EQ(centre(img), qRgb(255, 255, 0));
}

TEST_F(VtkThreadHostTest, FrameShownIsSignalledWhenANewFrameIsPainted) {
  int shown = 0;
  QObject::connect(&host_, &VtkThreadHost::frameShown, [&] { ++shown; });
  host_.setBackground(0, 1, 1);
  host_.grabFramebuffer();
  for (int i = 0; i < 500 && shown == 0; ++i) QTest::qWait(10);
  EXPECT_GT(shown, 0);
}

TEST_F(VtkThreadHostTest, AHiddenViewAppliesChangesButRendersOnlyWhenGrabbedOrShown) {
  host_.grabFramebuffer();
  host_.hide();
  const std::uint64_t before = host_.framesRendered();
  host_.setBackground(1, 0, 1);
  EXPECT_EQ(host_.runSync([] { return 5; }), std::optional<int>(5));
  EXPECT_EQ(host_.framesRendered(), before);
  EXPECT_EQ(centre(host_.grabFramebuffer()), qRgb(255, 0, 255));
  EXPECT_EQ(host_.framesRendered(), before + 1);
  host_.show();
  EXPECT_TRUE(host_.runSync([] {}));
  for (int i = 0; i < 500 && host_.framesRendered() == before + 1; ++i) QTest::qWait(10);
  EXPECT_GT(host_.framesRendered(), before + 1) << "showing the view renders it";
}

TEST_F(VtkThreadHostTest, AfterStoppingPostsAreDroppedAndGrabReturnsAtOnce) {
  host_.grabFramebuffer();
  host_.stopRendering();
  auto ran = std::make_shared<std::atomic<bool>>(false);
  host_.post([ran] { *ran = true; });
  EXPECT_FALSE(host_.runSync([ran] {
    *ran = true;
    return 1;
  }));
  EXPECT_FALSE(host_.runSync([ran] { *ran = true; }));
  EXPECT_FALSE(*ran);
  EXPECT_TRUE(host_.grabFramebuffer().isNull());
}

// Asks from a stack frame of its own, which is gone by the time the late task runs. The answer is
// large so that a task writing into the caller's frame would overwrite much of it.
[[gnu::noinline]] std::optional<std::array<int, 256>> askFromAFrameThatEnds(
    TestHost& host, std::shared_ptr<std::atomic<int>> runs) {
  return host.runSync([runs] {
    ++*runs;
    std::array<int, 256> answer{};
    answer.fill(7);
    return answer;
  });
}

// Reuses the stack where that frame was, and checks nothing else wrote there meanwhile.
[[gnu::noinline]] bool stackStaysAsWritten() {
  volatile int junk[2048];
  for (int i = 0; i < 2048; ++i) junk[i] = -i;
  bool same = true;
  for (int i = 0; i < 2048; ++i) same = same && junk[i] == -i;
  return same;
}

TEST_F(VtkThreadHostTest, ATimedOutRunSyncLeavesTheLateTaskNothingOfItsCaller) {
  // Holds the render thread until released; the promise's destructor releases it too, so a failing
  // test cannot leave the thread blocked.
  std::promise<void> release;
  host_.post([gate = release.get_future().share()] { gate.wait(); });
  host_.setAnswerTimeout(std::chrono::milliseconds(20));
  auto runs = std::make_shared<std::atomic<int>>(0);
  // The render thread is held, so the task cannot have run: the call must give up.
  EXPECT_FALSE(askFromAFrameThatEnds(host_, runs).has_value());
  EXPECT_EQ(runs->load(), 0);
  EXPECT_FALSE(host_.runSync([] {}));
  host_.setAnswerTimeout(VtkThreadHost::kDefaultAnswerTimeout);
  release.set_value();
  // The late tasks now run, into the state they share with the calls that gave up, while this
  // frame reuses the stack the first call had; the host keeps answering.
  EXPECT_TRUE(stackStaysAsWritten());
  EXPECT_EQ(host_.runSync([] { return 42; }), std::optional<int>(42));
  EXPECT_EQ(runs->load(), 1);
  EXPECT_TRUE(stackStaysAsWritten());
  host_.setBackground(0, 1, 0);
  EXPECT_EQ(centre(host_.grabFramebuffer()), qRgb(0, 255, 0));
}

TEST_F(VtkThreadHostTest, AHostTakesOneSceneOnly) {
  EXPECT_THROW(host_.adoptScene(std::make_unique<TestScene>()), std::logic_error);
  EXPECT_THROW(host_.adoptScene(std::unique_ptr<TestScene>()), std::invalid_argument);
}

// What ran on the render thread and when the scene went, in order.
struct Log {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> events;
  void add(const std::string& e) {
    {
      std::lock_guard lock(mutex);
      events.push_back(e);
    }
    changed.notify_all();
  }
};

class LoggingScene : public TestScene {
 public:
  explicit LoggingScene(std::shared_ptr<Log> log) : log_(std::move(log)) {}
  ~LoggingScene() override { log_->add("scene destroyed"); }
  std::shared_ptr<Log> log_;
};

class LoggingHost : public VtkThreadHost {
 public:
  explicit LoggingHost(std::shared_ptr<Log> log)
      : scene_(adoptScene(std::make_unique<LoggingScene>(std::move(log)))) {}
  // A task that holds the render thread until the scene is destroyed, or 300 ms at most: a host
  // that destroyed its scene before stopping its thread would let it run on into a dead scene.
  void postHeldTask() {
    post([scene = scene_] {
      const std::shared_ptr<Log> log = scene->log_;
      log->add("task started");
      std::unique_lock lock(log->mutex);
      log->changed.wait_for(lock, std::chrono::milliseconds(300), [&] {
        return std::find(log->events.begin(), log->events.end(), "scene destroyed") !=
               log->events.end();
      });
      lock.unlock();
      scene->renderer_->SetBackground(0, 0, 1);
      log->add("task finished");
    });
  }
  using VtkThreadHost::runSync;
  LoggingScene* const scene_;
};

TEST(VtkThreadHostOwnership, TheHostStopsItsThreadBeforeItDestroysItsScene) {
  auto log = std::make_shared<Log>();
  {
    LoggingHost host(log);
    ASSERT_TRUE(host.runSync([] {}));
    host.postHeldTask();
    std::unique_lock lock(log->mutex);
    ASSERT_TRUE(log->changed.wait_for(lock, std::chrono::seconds(10), [&] {
      return !log->events.empty() && log->events.back() == "task started";
    }));
  }  // destroyed while its render thread is inside the task
  const std::vector<std::string> want = {"task started", "task finished", "scene destroyed"};
  EXPECT_EQ(log->events, want);
}

}  // namespace
}  // namespace ballcloth::widgets
