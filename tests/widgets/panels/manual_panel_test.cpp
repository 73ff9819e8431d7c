#include "widgets/panels/manual_panel.h"

#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include "model/equilibrium_solver.h"

namespace ballcloth::widgets {
namespace {

TEST(ManualPanel, SolvesAsTheSliderMovesAndAgreesWithAColdSolve) {
  ManualPanel panel;
  QSignalSpy spy(&panel, &ManualPanel::equilibriumChanged);
  const model::EquilibriumSolver solver{model::Params{}};
  for (int ticks : {20, 60, 120, -80}) {
    panel.slider(1)->setValue(ticks);
    const model::Equilibrium cold = solver.solve(Eigen::Vector2d(0.0, ticks / 10.0));
    ASSERT_TRUE(cold.ok());
    ASSERT_TRUE(panel.equilibrium().ok());
    EXPECT_DOUBLE_EQ(panel.input().y(), ticks / 10.0);
    EXPECT_NEAR(panel.spinBox(1)->value(), ticks / 10.0, 1e-9);  // the spin box follows
    EXPECT_LT((panel.equilibrium().Xc - cold.Xc).norm(), 1e-6);  // warm start, same answer
  }
  EXPECT_EQ(spy.count(), 4);
}

TEST(ManualPanel, ArrowKeysStepATenthOfAMillimetreAndDoubleClickZeroes) {
  ManualPanel panel;
  panel.show();
  panel.setInput({5.0, 0.0});
  QTest::keyClick(panel.slider(0), Qt::Key_Right);
  EXPECT_NEAR(panel.input().x(), 5.1, 1e-12);
  QTest::keyClick(panel.slider(0), Qt::Key_PageDown);
  EXPECT_NEAR(panel.input().x(), 4.1, 1e-12);
  QTest::mouseDClick(panel.slider(0), Qt::LeftButton);
  EXPECT_EQ(panel.input().x(), 0.0);
  panel.setInput({0.0, -7.0});
  QTest::mouseDClick(panel.spinBox(1)->findChild<QLineEdit*>(), Qt::LeftButton);
  EXPECT_EQ(panel.input().y(), 0.0);
}

TEST(ManualPanel, ClampsToTheTravel) {
  ManualPanel panel;
  panel.setTravelMm(10.0);
  panel.setInput({25.0, -30.0});
  EXPECT_EQ(panel.input(), Eigen::Vector2d(10.0, -10.0));
}

TEST(ManualPanel, SaysNoEquilibriumAtOnce) {
  ManualPanel panel;
  panel.setTravelMm(80.0);       // far beyond the bench's travel, to reach a slack strand
  panel.setInput({60.0, 0.0});  // z1 = 60 mm: strand 1 would be slack (bench geometry)
  ASSERT_FALSE(panel.equilibrium().ok());
  const auto* status = panel.findChild<QLabel*>(QStringLiteral("equilibriumStatus"));
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("No equilibrium"))) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QString::fromStdString(panel.equilibrium().reason)));
  panel.setInput({5.0, 0.0});  // and recovers as soon as there is one again
  EXPECT_TRUE(panel.equilibrium().ok());
}

}  // namespace
}  // namespace ballcloth::widgets
