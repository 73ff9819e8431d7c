#include "app/gui/screen_fit.h"

#include <gtest/gtest.h>

namespace ballcloth::gui {
namespace {

const QRect kProjector(0, 0, 1024, 640);
const QMargins kFrame(2, 28, 2, 2);  // a typical title bar and thin borders

QRect frameOf(const QRect& client) { return client.marginsAdded(kFrame); }

TEST(FitWindowToScreen, ShrinksTheDefaultSizeSoTheFrameFitsASmallScreen) {
  const QRect fitted = fitWindowToScreen(QRect(0, 0, 1280, 800), kFrame, kProjector);
  EXPECT_TRUE(kProjector.contains(frameOf(fitted)))
      << frameOf(fitted).width() << "x" << frameOf(fitted).height();
  EXPECT_EQ(frameOf(fitted).size(), kProjector.size());  // as large as the screen allows
}

TEST(FitWindowToScreen, MovesAWindowBackFromAnEdgeKeepingItsSize) {
  // Saved on a second monitor to the right, or hanging over the bottom.
  for (const QRect saved :
       {QRect(1500, 100, 800, 500), QRect(300, 400, 800, 500), QRect(-400, -50, 800, 500)}) {
    const QRect fitted = fitWindowToScreen(saved, kFrame, kProjector);
    EXPECT_EQ(fitted.size(), saved.size());
    EXPECT_TRUE(kProjector.contains(frameOf(fitted)));
  }
}

TEST(FitWindowToScreen, LeavesAWindowThatFitsWhereItIs) {
  const QRect inside(100, 80, 600, 400);
  EXPECT_EQ(fitWindowToScreen(inside, kFrame, kProjector), inside);
}

TEST(FitWindowToScreen, AScreenOffsetInTheDesktopIsRespected) {
  const QRect second(1920, 0, 1024, 640);
  const QRect fitted = fitWindowToScreen(QRect(0, 0, 1280, 800), kFrame, second);
  EXPECT_TRUE(second.contains(frameOf(fitted)));
}

TEST(FitWindowToScreen, AMinimumLargerThanTheScreenWinsAndKeepsTheTitleBarOnScreen) {
  const QRect fitted =
      fitWindowToScreen(QRect(50, 50, 1280, 800), kFrame, kProjector, QSize(1100, 700));
  EXPECT_EQ(fitted.size(), QSize(1100, 700));
  EXPECT_EQ(frameOf(fitted).topLeft(), kProjector.topLeft());
}

}  // namespace
}  // namespace ballcloth::gui
