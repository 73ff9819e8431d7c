#include "app/gui/main_menus.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>

namespace ballcloth::gui {

MainMenus::MainMenus(QMenuBar* bar, QObject* parent) : QObject(parent) {
  auto add = [](QMenu* menu, const QKeySequence& key) {
    QAction* a = menu->addAction(QString());
    a->setShortcut(key);
    return a;
  };
  for (QMenu*& m : menus_) {
    m = bar->addMenu(QString());
  }
  auto [file, hand, bench, view, help] = menus_;
  actions_.open = add(file, QKeySequence::Open);
  actions_.identify = add(file, QKeySequence(Qt::CTRL | Qt::Key_I));
  actions_.saveIdentified = add(file, QKeySequence());
  actions_.saveIdentified->setEnabled(false);
  actions_.exportCsv = add(file, QKeySequence(Qt::CTRL | Qt::Key_E));
  actions_.screenshot = add(file, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addSeparator();
  actions_.quit = add(file, QKeySequence::Quit);

  actions_.connectSim = add(hand, QKeySequence(Qt::CTRL | Qt::Key_K));
  actions_.disconnect = add(hand, QKeySequence());
  hand->addSeparator();
  actions_.start = add(hand, QKeySequence(Qt::Key_F5));
  actions_.stop = add(hand, QKeySequence(Qt::SHIFT | Qt::Key_F5));
  // Esc itself belongs to the run control's application-wide shortcut; the menu shows it.
  actions_.estop = add(hand, QKeySequence());
  hand->addSeparator();
  actions_.useIdentified = add(hand, QKeySequence());
  actions_.useIdentified->setCheckable(true);
  actions_.useIdentified->setEnabled(false);

  actions_.benchSetup = add(bench, QKeySequence());
  bench->addSeparator();
  actions_.benchPorts = add(bench, QKeySequence());
  actions_.benchServos = add(bench, QKeySequence());
  actions_.benchZero = add(bench, QKeySequence());
  actions_.benchImu = add(bench, QKeySequence());
  actions_.benchSaveProfile = add(bench, QKeySequence());
  bench->addSeparator();
  actions_.benchOpenProfile = add(bench, QKeySequence());

  actions_.resetView = add(view, QKeySequence(Qt::CTRL | Qt::Key_R));
  actions_.viewFront = add(view, QKeySequence(Qt::CTRL | Qt::Key_1));
  actions_.viewTop = add(view, QKeySequence(Qt::CTRL | Qt::Key_2));
  actions_.viewSide = add(view, QKeySequence(Qt::CTRL | Qt::Key_3));
  view->addSeparator();
  actions_.pausePlots = add(view, QKeySequence(Qt::Key_P));
  actions_.playPause = add(view, QKeySequence(Qt::Key_Space));
  actions_.about = add(help, QKeySequence::HelpContents);
  retranslate();
}

void MainMenus::retranslate() {
  menus_[0]->setTitle(tr("&File"));
  menus_[1]->setTitle(tr("&Hand"));
  menus_[2]->setTitle(tr("&Bench"));
  menus_[3]->setTitle(tr("&View"));
  menus_[4]->setTitle(tr("&Help"));
  actions_.open->setText(tr("&Open session…"));
  actions_.identify->setText(tr("&Identify from session…"));
  actions_.saveIdentified->setText(tr("Save identified &model…"));
  actions_.exportCsv->setText(tr("&Export plots as CSV…"));
  actions_.screenshot->setText(tr("Save 3-D view as &PNG…"));
  actions_.quit->setText(tr("&Quit"));
  actions_.connectSim->setText(tr("Connect &simulated hand"));
  actions_.disconnect->setText(tr("&Disconnect"));
  actions_.start->setText(tr("&Start"));
  actions_.stop->setText(tr("S&top"));
  actions_.estop->setText(tr("&Emergency stop") + QStringLiteral("\tEsc"));
  actions_.useIdentified->setText(tr("&Use identified model"));
  actions_.benchSetup->setText(tr("Bench &set-up…"));
  actions_.benchPorts->setText(tr("&Ports…"));
  actions_.benchServos->setText(tr("S&ervos…"));
  actions_.benchZero->setText(tr("Fingertip &zero and direction…"));
  actions_.benchImu->setText(tr("&IMU…"));
  actions_.benchSaveProfile->setText(tr("Save bench &profile…"));
  actions_.benchOpenProfile->setText(tr("&Open bench profile…"));
  actions_.resetView->setText(tr("&Reset 3-D view"));
  actions_.viewFront->setText(tr("3-D view from the &front"));
  actions_.viewTop->setText(tr("3-D view from &above"));
  actions_.viewSide->setText(tr("3-D view from the s&ide"));
  actions_.pausePlots->setText(tr("&Pause plots"));
  actions_.playPause->setText(tr("Replay: play / pause"));
  actions_.about->setText(tr("&About ballcloth"));
}

}  // namespace ballcloth::gui
