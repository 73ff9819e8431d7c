// The calibration store on real files in a temporary folder, alone and behind the parameters
// panel: a save reads back equal, a missing or damaged file and an invalid calibration are
// reported with the path and the reason, and nothing invalid is written.
#include "app/gui/calibration_store.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "widgets/panels/parameters_panel.h"

namespace ballcloth::gui {
namespace {

constexpr int kFileTimeoutMs = 10000;

device::dxl::FingertipCalibration benchCalibration() {
  device::dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 1800;
  c.fingers[1].zeroTicks = 2210;
  c.fingers[1].sign = -1;
  c.fingers[0].mmPerTick = 0.0131;
  return c;
}

TEST(CalibrationStore, ASavedCalibrationLoadsBackEqual) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("cal.json"));
  CalibrationStore store;
  QSignalSpy saved(&store, &CalibrationStore::saved);
  QSignalSpy loaded(&store, &CalibrationStore::loaded);
  store.save(path, benchCalibration());
  ASSERT_TRUE(saved.wait(kFileTimeoutMs));
  EXPECT_EQ(saved.at(0).at(0).toString(), path);
  store.load(path);
  ASSERT_TRUE(loaded.wait(kFileTimeoutMs));
  EXPECT_EQ(loaded.at(0).at(0).toString(), path);
  const auto c = loaded.at(0).at(1).value<device::dxl::FingertipCalibration>();
  const auto expected = benchCalibration();
  for (std::size_t i = 0; i < c.fingers.size(); ++i) {
    EXPECT_EQ(c.fingers[i].servoId, expected.fingers[i].servoId);
    EXPECT_EQ(c.fingers[i].zeroTicks, expected.fingers[i].zeroTicks);
    EXPECT_EQ(c.fingers[i].sign, expected.fingers[i].sign);
    EXPECT_DOUBLE_EQ(c.fingers[i].mmPerTick, expected.fingers[i].mmPerTick);
  }
  EXPECT_EQ(store.pending(), 0);
}

TEST(CalibrationStore, ReportsMissingDamagedAndInvalidFilesByNameAndReason) {
  QTemporaryDir dir;
  CalibrationStore store;
  QSignalSpy loadFailed(&store, &CalibrationStore::loadFailed);
  QSignalSpy saveFailed(&store, &CalibrationStore::saveFailed);
  const QString missing = dir.filePath(QStringLiteral("missing.json"));
  store.load(missing);
  ASSERT_TRUE(loadFailed.wait(kFileTimeoutMs));
  EXPECT_EQ(loadFailed.at(0).at(0).toString(), missing);
  EXPECT_FALSE(loadFailed.at(0).at(1).toString().isEmpty());

  const QString damaged = dir.filePath(QStringLiteral("damaged.json"));
  QFile file(damaged);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{\"fingers\": [");
  file.close();
  store.load(damaged);
  ASSERT_TRUE(loadFailed.wait(kFileTimeoutMs));
  EXPECT_EQ(loadFailed.at(1).at(0).toString(), damaged);
  EXPECT_FALSE(loadFailed.at(1).at(1).toString().isEmpty());

  device::dxl::FingertipCalibration bad = benchCalibration();
  bad.fingers[0].sign = 0;
  const QString invalid = dir.filePath(QStringLiteral("invalid.json"));
  store.save(invalid, bad);
  ASSERT_EQ(saveFailed.count(), 1) << "refused before any file is touched";
  EXPECT_EQ(saveFailed.at(0).at(0).toString(), invalid);
  EXPECT_FALSE(saveFailed.at(0).at(1).toString().isEmpty());
  EXPECT_FALSE(QFile::exists(invalid));
}

// Through the panel: a load request sets the panel's values and says so; a failure says why.
TEST(CalibrationStore, ThePanelAsksForFilesAndShowsTheOutcome) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("cal.json"));
  CalibrationStore store;
  widgets::ParametersPanel panel;
  connectCalibrationStore(store, panel);
  QSignalSpy saved(&store, &CalibrationStore::saved);
  QSignalSpy loaded(&store, &CalibrationStore::loaded);
  QSignalSpy loadFailed(&store, &CalibrationStore::loadFailed);
  const auto statusTexts = [&] {
    QStringList all;
    for (const QLabel* l : panel.findChildren<QLabel*>()) all << l->text();
    return all.join(QLatin1Char('|'));
  };
  emit panel.calibrationSaveRequested(path, benchCalibration());
  ASSERT_TRUE(saved.wait(kFileTimeoutMs));
  EXPECT_TRUE(statusTexts().contains(QStringLiteral("Saved %1").arg(path)));
  EXPECT_NE(panel.calibration().fingers[1].zeroTicks, 2210);
  emit panel.calibrationLoadRequested(path);
  ASSERT_TRUE(loaded.wait(kFileTimeoutMs));
  EXPECT_EQ(panel.calibration().fingers[1].zeroTicks, 2210);
  EXPECT_EQ(panel.calibration().fingers[1].sign, -1);
  EXPECT_TRUE(statusTexts().contains(QStringLiteral("Loaded %1").arg(path)));
  const QString missing = dir.filePath(QStringLiteral("missing.json"));
  emit panel.calibrationLoadRequested(missing);
  ASSERT_TRUE(loadFailed.wait(kFileTimeoutMs));
  EXPECT_TRUE(statusTexts().contains(QStringLiteral("Could not load %1").arg(missing)));
  EXPECT_EQ(panel.calibration().fingers[1].zeroTicks, 2210);
}

}  // namespace
}  // namespace ballcloth::gui
