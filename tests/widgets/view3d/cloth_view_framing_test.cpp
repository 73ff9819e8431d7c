// The camera presets frame the whole hand at every size the main window lets the 3-D view take:
// the fingertips and the ball's silhouette project inside the view with a margin
// (ClothView::project is VTK's own projection of the frame on screen), and the rendered image shows
// the fingertip markers' colours away from its edges. A resize, and shapes that reach into the
// margin, frame the preset again; a camera the user moved is left alone.
#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tests/widgets/scene_support.h"
#include "widgets/view3d/cloth_scene.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::widgets {
namespace {

using testing::solvedEquilibrium;

// Free space the test asks for at each side, as a fraction of the view's width or height (the
// presets leave ClothScene::kFrameMargin of the half-size, i.e. 6%).
constexpr double kTestMargin = 0.03;

// Fingertips 1 (cyan) and 2 (blue), the two that the front view used to cut off, as shaded pixels.
bool isTip1(QRgb c) {
  return qGreen(c) > 60 && qGreen(c) > 2.2 * qRed(c) && qBlue(c) > 2.2 * qRed(c) &&
         std::abs(qGreen(c) - qBlue(c)) < 0.25 * std::max(qGreen(c), qBlue(c));
}
bool isTip2(QRgb c) {
  return qBlue(c) > 80 && qBlue(c) > 2.3 * qRed(c) && qBlue(c) > 1.35 * qGreen(c);
}

struct Preset {
  const char* name;
  std::function<void(ClothView&)> choose;
};

const Preset kPresets[] = {{"front", [](ClothView& v) { v.viewFromFront(); }},
                           {"top", [](ClothView& v) { v.viewFromTop(); }},
                           {"side", [](ClothView& v) { v.viewFromSide(); }}};

// The points that must be in view: each fingertip's extremes along the base axes, and the ball's
// along the base axes and the camera's right and up (its silhouette's extremes on screen).
std::vector<Eigen::Vector3d> handPoints(const model::Equilibrium& eq, const CameraPose& pose) {
  const double tip = ClothScene::kFingertipRadiusMm;
  const double R = testing::benchParams().R;
  const Eigen::Vector3d f = (pose.focalPoint - pose.position).normalized();
  const Eigen::Vector3d up = (pose.viewUp - pose.viewUp.dot(f) * f).normalized();
  const Eigen::Vector3d right = f.cross(up);
  std::vector<Eigen::Vector3d> pts;
  const std::vector<Eigen::Vector3d> directions = {
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), right, up};
  for (const Eigen::Vector3d& d : directions) {
    for (double s : {-1.0, 1.0}) {
      for (int i = 0; i < 3; ++i) pts.push_back(eq.curves[i].back() + s * tip * d);
      pts.push_back(eq.xG + s * R * d);
    }
  }
  return pts;
}

void expectInsideWithMargin(ClothView& view, const std::vector<Eigen::Vector3d>& pts,
                            const std::string& what) {
  const double mx = kTestMargin * view.width();
  const double my = kTestMargin * view.height();
  const std::vector<QPointF> projected = view.project(pts);
  ASSERT_EQ(projected.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d& x = pts[i];
    const QPointF& p = projected[i];
    EXPECT_TRUE(p.x() >= mx && p.x() <= view.width() - mx && p.y() >= my &&
                p.y() <= view.height() - my)
        << what << ": " << x.transpose() << " is at (" << p.x() << ", " << p.y() << ") in a "
        << view.width() << "x" << view.height() << " view";
  }
}

// Pixels matching pred, and whether all of them keep the margin from the image's edges.
template <typename Pred>
std::pair<int, bool> pixelsAwayFromEdges(const QImage& img, Pred pred) {
  const int mx = static_cast<int>(kTestMargin * img.width());
  const int my = static_cast<int>(kTestMargin * img.height());
  int count = 0;
  bool inside = true;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (!pred(img.pixel(x, y))) continue;
      ++count;
      inside = inside && x >= mx && x < img.width() - mx && y >= my && y < img.height() - my;
    }
  }
  return {count, inside};
}

class ClothViewFramingTest : public ::testing::TestWithParam<QSize> {
 protected:
  void SetUp() override {
    view_.resize(GetParam());
    // Each project() waits for the next frame; unpaced frames keep the round trips short.
    view_.setMaxFps(240);
    view_.setBallRadius(testing::benchParams().R);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
    ASSERT_EQ(view_.size(), GetParam());
  }
  QImage render() { return view_.grabFramebuffer().convertToFormat(QImage::Format_RGB32); }

  ClothView view_;
};

TEST_P(ClothViewFramingTest, EveryPresetShowsTheWholeHandWithAMargin) {
  // A tilted shape too: the raised fingertip is the one a tight frame would lose first.
  for (const Eigen::Vector2d& u : {Eigen::Vector2d(0, 0), Eigen::Vector2d(18, -18)}) {
    const model::Equilibrium eq = solvedEquilibrium(u);
    ASSERT_TRUE(eq.ok());
    view_.setEquilibrium(eq);
    for (const Preset& preset : kPresets) {
      SCOPED_TRACE(std::string(preset.name) + " at u = (" + std::to_string(u.x()) + ", " +
                   std::to_string(u.y()) + ")");
      preset.choose(view_);
      const QImage img = render();
      ASSERT_FALSE(img.isNull()) << view_.renderError().toStdString();
      QDir().mkpath(QDir::tempPath() + "/ballcloth-widgets");
      img.save(QDir::tempPath() + QStringLiteral("/ballcloth-widgets/framing_%1x%2_%3_u%4.png")
                                      .arg(view_.width())
                                      .arg(view_.height())
                                      .arg(QString::fromLatin1(preset.name))
                                      .arg(u.x()));
      expectInsideWithMargin(view_, handPoints(eq, view_.cameraPose()), preset.name);
      const auto [tip1, tip1Inside] = pixelsAwayFromEdges(img, isTip1);
      const auto [tip2, tip2Inside] = pixelsAwayFromEdges(img, isTip2);
      EXPECT_GT(tip1, 8) << "fingertip 1 is not in the image";
      EXPECT_GT(tip2, 8) << "fingertip 2 is not in the image";
      EXPECT_TRUE(tip1Inside && tip2Inside) << "a fingertip marker reaches the image's edge";
      // Where the projection puts each of those fingertips, the image shows its colour nearby.
      // (Within twice the tip's radius on screen: seen from above, its finger covers the middle.)
      const CameraPose pose = view_.cameraPose();
      const Eigen::Vector3d right =
          (pose.focalPoint - pose.position).cross(pose.viewUp).normalized();
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector3d tip = eq.curves[i].back();
        const std::vector<QPointF> p = view_.project(
            std::vector<Eigen::Vector3d>{tip, tip + ClothScene::kFingertipRadiusMm * right});
        const QPointF c = p[0];
        const QPointF edge = p[1];
        const int reach = static_cast<int>(2 * std::hypot(edge.x() - c.x(), edge.y() - c.y())) + 2;
        int near = 0;
        for (int dy = -reach; dy <= reach; ++dy) {
          for (int dx = -reach; dx <= reach; ++dx) {
            const QPoint q = c.toPoint() + QPoint(dx, dy);
            if (!img.rect().contains(q)) continue;
            near += (i == 0 ? isTip1(img.pixel(q)) : isTip2(img.pixel(q))) ? 1 : 0;
          }
        }
        EXPECT_GT(near, 0) << "fingertip " << i + 1 << " is not where the camera projects it";
      }
    }
  }
}

TEST_P(ClothViewFramingTest, APresetStaysFramedThroughAResizeAndASpin) {
  view_.setEquilibrium(solvedEquilibrium({0, 0}));
  view_.viewFromFront();
  render();
  // The other shape of the window: the preset frames itself again for the new aspect.
  const QSize other(GetParam().height() + 100, std::max(400, GetParam().width() / 2));
  view_.resize(other);
  // A spin input of 20 mm: shapes reaching into the margin widen the frame.
  for (int k = 0; k < 12; ++k) {
    const double ph = 2 * M_PI * k / 12;
    const model::Equilibrium eq =
        solvedEquilibrium({20 * std::cos(ph + 5 * M_PI / 6), 20 * std::cos(ph + 7 * M_PI / 6)});
    ASSERT_TRUE(eq.ok());
    view_.setEquilibrium(eq);
    render();
    SCOPED_TRACE("spin step " + std::to_string(k));
    expectInsideWithMargin(view_, handPoints(eq, view_.cameraPose()), "front, spinning");
  }
}

TEST_P(ClothViewFramingTest, ACameraTheUserMovedIsLeftAloneOnResize) {
  view_.setEquilibrium(solvedEquilibrium({0, 0}));
  render();
  testing::dragLeft(&view_, {view_.width() / 2.0, view_.height() / 2.0},
                    {view_.width() / 2.0 + 60, view_.height() / 2.0}, 4);
  const CameraPose moved = view_.cameraPose();
  view_.resize(view_.size() + QSize(80, 40));
  view_.setEquilibrium(solvedEquilibrium({18, -18}));
  render();
  const CameraPose after = view_.cameraPose();
  EXPECT_LT((after.position - moved.position).norm(), 1e-9);
  EXPECT_LT((after.focalPoint - moved.focalPoint).norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(ViewSizes, ClothViewFramingTest,
                         ::testing::Values(QSize(300, 400), QSize(640, 480), QSize(900, 700),
                                           QSize(1600, 500)),
                         [](const ::testing::TestParamInfo<QSize>& info) {
                           return std::to_string(info.param.width()) + "x" +
                                  std::to_string(info.param.height());
                         });

}  // namespace
}  // namespace ballcloth::widgets
