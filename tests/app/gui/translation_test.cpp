#include "app/gui/translation.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QPushButton>
#include <QRegularExpression>
#include <QTranslator>

#include "app/gui/about_dialog.h"
#include "tests/app/gui/translation_support.h"
#include "model/linear_map.h"
#include "widgets/common/model_text.h"
#include "widgets/panels/run_control.h"

namespace ballcloth::gui {
namespace {

TEST(Translation, JapaneseLoadsAndReachesTheWidgets) {
  QString error;
  EXPECT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja")) << error.toStdString();
  widgets::RunControl control;
  EXPECT_EQ(control.startButton()->text(), QStringLiteral("開始"));
  EXPECT_EQ(control.emergencyStopButton()->text(), QStringLiteral("非常停止（Esc）"));
  EXPECT_TRUE(aboutText().contains(QStringLiteral("モデルの既知の限界")));
  removeTranslations();
  widgets::RunControl english;
  EXPECT_EQ(english.startButton()->text(), QStringLiteral("Start"));
}

// Texts from classes outside QObject (Q_DECLARE_TR_FUNCTIONS) are looked up under the context the
// macro names, which must be the one lupdate files them under.
TEST(Translation, TheModelsTextsAreTranslatedToo) {
  model::LinearFit fit;
  fit.status = model::FitStatus::kTooFewSolved;
  fit.solved = 3;
  fit.inputs = 121;
  const QString english = widgets::ModelText::fitStatus(fit);
  ASSERT_TRUE(english.startsWith(QStringLiteral("only 3 of 121"))) << english.toStdString();
  QString error;
  ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"));
  const QString japanese = widgets::ModelText::fitStatus(fit);
  removeTranslations();
  EXPECT_NE(japanese, english);
  EXPECT_TRUE(japanese.contains(QRegularExpression(QStringLiteral("[\\x{3040}-\\x{30ff}\\x{4e00}-\\x{9fff}]"))))
      << japanese.toStdString();
  EXPECT_TRUE(japanese.contains(QStringLiteral("121"))) << "the numbers stay";
}

TEST(Translation, EnglishNeedsNoFileAndAnUnknownLanguageSaysSo) {
  EXPECT_EQ(installTranslation(*qApp, QStringLiteral("en")), QStringLiteral("en"));
  QString error;
  EXPECT_EQ(installTranslation(*qApp, QStringLiteral("sw"), &error), QStringLiteral("en"));
  EXPECT_TRUE(error.contains(QStringLiteral("sw"))) << error.toStdString();
  removeTranslations();
}

TEST(Translation, EveryJapaneseMessageIsTranslated) {
  QFile ts(QStringLiteral(BALLCLOTH_SOURCE_DIR "/translations/ballcloth_ja.ts"));
  ASSERT_TRUE(ts.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(ts.readAll());
  const qsizetype messages = text.count(QStringLiteral("<message"));
  EXPECT_GT(messages, 150);
  EXPECT_EQ(text.count(QStringLiteral("type=\"unfinished\"")), 0);
  EXPECT_EQ(text.count(QRegularExpression(QStringLiteral("<translation>\\s*</translation>"))), 0);
}

}  // namespace
}  // namespace ballcloth::gui
