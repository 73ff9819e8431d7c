// The threaded host's contract: posted changes run on the render thread, in order, off the UI
// thread; keyed changes merge so a slow render never builds a backlog; grabFramebuffer() waits for
// a frame showing everything posted before it; stopping drops later posts without hanging.
#include "widgets/view3d/vtk_thread_host.h"

#include <gtest/gtest.h>

#include <QTest>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>
#include <vtkRenderer.h>

namespace ballcloth::widgets {
namespace {

// Exposes the protected interface a subclass uses, with a renderer whose background the tests set.
class TestHost : public VtkThreadHost {
 public:
  TestHost() : renderer_(vtkSmartPointer<vtkRenderer>::New()) {
    renderer_->SetBackground(0, 0, 0);
    addRenderer(renderer_);
  }
  ~TestHost() override { stopRendering(); }

  void setBackground(double r, double g, double b, const std::string& key = "background") {
    post([this, r, g, b] { renderer_->SetBackground(r, g, b); }, key);
  }
  using VtkThreadHost::post;
  using VtkThreadHost::runSync;
  using VtkThreadHost::stopRendering;

  vtkSmartPointer<vtkRenderer> renderer_;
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
  std::vector<int> order;  // written only on the render thread, read after runSync
  std::thread::id ran;
  for (int i = 0; i < 50; ++i) host_.post([&order, i] { order.push_back(i); });
  host_.runSync([&] { ran = std::this_thread::get_id(); });
  EXPECT_NE(ran, ui);
  ASSERT_EQ(order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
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
  host_.runSync([] {});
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
  bool applied = false;
  host_.setBackground(1, 0, 1);
  host_.runSync([&] { applied = true; });
  EXPECT_TRUE(applied);
  EXPECT_EQ(host_.framesRendered(), before);
  EXPECT_EQ(centre(host_.grabFramebuffer()), qRgb(255, 0, 255));
  EXPECT_EQ(host_.framesRendered(), before + 1);
  host_.show();
  host_.runSync([] {});
  for (int i = 0; i < 500 && host_.framesRendered() == before + 1; ++i) QTest::qWait(10);
  EXPECT_GT(host_.framesRendered(), before + 1) << "showing the view renders it";
}

TEST_F(VtkThreadHostTest, AfterStoppingPostsAreDroppedAndGrabReturnsAtOnce) {
  host_.grabFramebuffer();
  host_.stopRendering();
  bool ran = false;
  host_.post([&] { ran = true; });
  host_.runSync([&] { ran = true; });
  EXPECT_FALSE(ran);
  EXPECT_TRUE(host_.grabFramebuffer().isNull());
}

}  // namespace
}  // namespace ballcloth::widgets
