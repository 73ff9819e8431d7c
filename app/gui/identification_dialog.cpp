#include "app/gui/identification_dialog.h"

#include <QEvent>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "app/gui/identification_service.h"
#include "app/gui/identification_text.h"

namespace ballcloth::gui {

IdentificationDialog::IdentificationDialog(IdentificationService& service, QWidget* parent)
    : QDialog(parent), service_(service) {
  setObjectName(QStringLiteral("identificationDialog"));
  sessions_ = new QListWidget(this);
  sessions_->setObjectName(QStringLiteral("identifiedSessions"));
  sessions_->setMaximumHeight(90);
  report_ = new QPlainTextEdit(this);
  report_->setObjectName(QStringLiteral("identificationReport"));
  report_->setReadOnly(true);
  report_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  report_->setMinimumSize(620, 240);
  save_ = new QPushButton(this);
  save_->setObjectName(QStringLiteral("saveIdentifiedModel"));
  use_ = new QPushButton(this);
  use_->setObjectName(QStringLiteral("useIdentifiedModel"));
  use_->setCheckable(true);
  close_ = new QPushButton(this);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(save_);
  buttons->addWidget(use_);
  buttons->addStretch(1);
  buttons->addWidget(close_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(sessions_);
  layout->addWidget(report_, 1);
  layout->addLayout(buttons);

  connect(sessions_, &QListWidget::currentRowChanged, this, [this](int row) {
    service_.choose(row);
    showSelected();
  });
  connect(save_, &QPushButton::clicked, this, &IdentificationDialog::saveRequested);
  connect(use_, &QPushButton::toggled, &service_, &IdentificationService::setInUse);
  connect(close_, &QPushButton::clicked, this, &QDialog::close);
  connect(&service_, &IdentificationService::started, this, &IdentificationDialog::refresh);
  connect(&service_, &IdentificationService::finished, this, &IdentificationDialog::refresh);
  connect(&service_, &IdentificationService::modelInUseChanged, this, &IdentificationDialog::showSelected);
  retranslate();
  refresh();
}

QString IdentificationDialog::reportText() const { return report_->toPlainText(); }

void IdentificationDialog::refresh() {
  {
    const QSignalBlocker block(sessions_);
    sessions_->clear();
    for (const SessionIdentificationResult& r : service_.results()) {
      sessions_->addItem(IdentificationText::summary(r));
    }
    const int row = service_.chosen() >= 0 ? service_.chosen() : 0;
    if (sessions_->count() > 0) sessions_->setCurrentRow(row);
  }
  showSelected();
}

void IdentificationDialog::showSelected() {
  const auto& results = service_.results();
  const int row = sessions_->currentRow();
  if (service_.busy()) {
    report_->setPlainText(tr("Identifying…"));
  } else if (row >= 0 && row < static_cast<int>(results.size())) {
    report_->setPlainText(IdentificationText::report(results[static_cast<std::size_t>(row)]));
  } else {
    report_->clear();
  }
  const bool usable = !service_.busy() && service_.model() && row == service_.chosen();
  save_->setEnabled(usable);
  use_->setEnabled(usable);
  const QSignalBlocker block(use_);
  use_->setChecked(service_.inUse());
}

void IdentificationDialog::retranslate() {
  setWindowTitle(tr("Identification"));
  save_->setText(tr("Save identified model…"));
  use_->setText(tr("Use identified model"));
  close_->setText(tr("Close"));
  refresh();
}

void IdentificationDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

}  // namespace ballcloth::gui
