#include "app/gui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QShowEvent>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include "app/gui/about_dialog.h"
#include "app/gui/app_settings.h"
#include "app/gui/bench_profile_binding.h"
#include "app/gui/hand_binding.h"
#include "app/gui/identification_binding.h"
#include "app/gui/link_status.h"
#include "app/gui/main_menus.h"
#include "app/gui/run_launcher.h"
#include "app/gui/screen_fit.h"
#include "app/gui/startup_choice.h"
#include "app/gui/timeline_binding.h"
#include "app/gui/view_router.h"
#include "widgets/common/model_text.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/orbit_panel.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/physics_fit_box.h"
#include "widgets/panels/replay_timeline.h"
#include "widgets/panels/run_control.h"
#include "widgets/panels/simulated_bench_editor.h"
#include "widgets/panels/spin_panel.h"
#include "widgets/panels/sweep_panel.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/plots/time_plots.h"
#include "widgets/setup/bench_setup_wizard.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {
namespace {

// IMU rate of the simulated hand for the --bench figures (else the bench model's, 50 Hz for its
// presets).
constexpr double kBenchImuHz = 200.0;

}  // namespace

MainWindow::MainWindow(const GuiOptions& options, AppSettings& settings, QWidget* parent)
    : QMainWindow(parent), options_(options), settings_(settings) {
  setObjectName(QStringLiteral("MainWindow"));
  buildPanels();
  profiles_ = std::make_unique<ProfileController>(
      settings_,
      ProfileController::Panels{controlsDock_->connection(), controlsDock_->parameters()});
  launcher_ = std::make_unique<RunLauncher>(
      controller_, settings_,
      RunLauncher::Panels{controlsDock_->spin(), controlsDock_->orbit(),
                          controlsDock_->parameters()},
      QString::fromStdString(options_.recordDir));
  // Before the HandBinding: the views are reset on connect before a waiting run starts.
  router_ = std::make_unique<ViewRouter>(controller_, *controlsDock_, *launcher_,
                                         ViewRouter::Views{view_, orbitPlot_, timePlots_},
                                         settings_.params());
  timelineBinding_ = std::make_unique<TimelineBinding>(
      *timeline_, controller_, [router = router_.get()] { return router->shownTimeS(); });
  connect(launcher_.get(), &RunLauncher::startFailed, this,
          [this](const QString& error) { message_->setText(tr("Cannot start: %1").arg(error)); });
  connect(profiles_.get(), &ProfileController::message, message_, &QLabel::setText);
  connect(profiles_.get(), &ProfileController::done, &wiring_,
          [this](const widgets::ConnectionChoice& c, ProfileController::Then then, bool opened) {
            onProfileDone(c, then, opened);
          });
  wirePanels();
  buildMenus();
  hand_ = std::make_unique<HandBinding>(
      controller_, *launcher_,
      HandBinding::Parts{controlsDock_, linkStatus_, message_, timelineDock_, timeline_,
                         &menus_->actions()});
  // A close waits for the hand to go (closeEvent()); then the window closes for real.
  connect(&controller_, &HandController::requestsChanged, &wiring_, [this] {
    if (closing_ && !controller_.isConnected() && !controller_.isConnecting() &&
        !controller_.isDisconnecting()) {
      QTimer::singleShot(0, this, &MainWindow::close);
    }
  });
  retranslate();

  // Restore what the operator had; the command line wins over the settings.
  controlsDock_->parameters()->setParams(settings_.params());
  controlsDock_->spin()->setTarget(options_.spinDegPerS.value_or(settings_.spinDegPerS()),
                                   settings_.spinFHz());
  controlsDock_->orbit()->setOrbit(settings_.orbit());
  resize(1280, 800);
  restoreGeometry(settings_.windowGeometry());
  // Neither the default size nor a layout saved on a bigger monitor may leave the window larger
  // than this screen (a 1024x640 projector at a demo, say); showEvent() checks again with the
  // window manager's frame.
  fitToScreen();
  restoreState(settings_.windowState());
  if (const auto pose = settings_.cameraPose()) view_->setCameraPose(*pose);
  timelineDock_->hide();  // shown when a replay is open, whatever the saved layout says

  if (options_.demo == Demo::kSpin) setMode(Mode::kSpin);
  if (options_.demo == Demo::kOrbit) setMode(Mode::kOrbit);
  if (options_.demo != Demo::kNone) launcher_->request(mode(), true);
  controlsDock_->parameters()->fitNow();
  start();
  controlsDock_->connection()->refreshPorts();
}

MainWindow::~MainWindow() {
  // The set-up pages read the profile controller's context: they go first.
  delete benchWizard_;
}

void MainWindow::start() {
  const StartupChoice choice = chooseStartup(
      options_,
      StartupSettings{settings_.connection(), settings_.benchProfilePath().toStdString()});
  controlsDock_->connection()->setChoice(choice.connection);
  using Start = StartupChoice::Start;
  if (choice.start == Start::kReplay) openSession(QString::fromStdString(choice.replayDir));
  if (choice.profilePath.empty()) {
    if (choice.start == Start::kConnect) connectChoice(choice.connection);
    return;
  }
  // The hand connects once the profile is in use: its calibration, IMU correction and geometry
  // go with it.
  ProfileController::Then then = ProfileController::Then::kNothing;
  if (choice.start == Start::kConnect) then = ProfileController::Then::kConnect;
  if (choice.start == Start::kConnectBench) then = ProfileController::Then::kConnectBench;
  profiles_->open(QString::fromStdString(choice.profilePath), choice.profilePorts, then,
                  !choice.profileAsked);
}

void MainWindow::onProfileDone(const widgets::ConnectionChoice& choice,
                               ProfileController::Then then, bool opened) {
  using Then = ProfileController::Then;
  // A bench hand asked for with a profile that did not open would run on the wrong calibration:
  // the message says why and nothing connects.
  if (then == Then::kConnect || (then == Then::kConnectBench && opened)) connectChoice(choice);
}

void MainWindow::buildPanels() {
  view_ = new widgets::ClothView;
  orbitPlot_ = new widgets::OrbitPlot;
  timePlots_ = new widgets::TimePlots;
  auto* plots = new QSplitter(Qt::Vertical);
  plots->addWidget(orbitPlot_);
  plots->addWidget(timePlots_);
  plots->setStretchFactor(0, 2);
  plots->setStretchFactor(1, 3);
  auto* centre = new QSplitter(Qt::Horizontal);
  centre->setObjectName(QStringLiteral("centreSplitter"));
  centre->addWidget(view_);
  centre->addWidget(plots);
  centre->setStretchFactor(0, 1);
  centre->setStretchFactor(1, 1);
  centre->setSizes({560, 440});
  setCentralWidget(centre);

  controlsDock_ = new ControlDock(this);
  addDockWidget(Qt::LeftDockWidgetArea, controlsDock_);

  timeline_ = new widgets::ReplayTimeline;
  timelineDock_ = new QDockWidget;
  timelineDock_->setObjectName(QStringLiteral("timelineDock"));
  timelineDock_->setWidget(timeline_);
  addDockWidget(Qt::BottomDockWidgetArea, timelineDock_);

  linkStatus_ = new LinkStatus;
  message_ = new QLabel;
  message_->setObjectName(QStringLiteral("statusMessage"));
  planningModel_ = new QLabel;
  statusBar()->addWidget(message_, 1);
  statusBar()->addPermanentWidget(planningModel_);
  statusBar()->addPermanentWidget(linkStatus_);
}

void MainWindow::wirePanels() {
  widgets::ParametersPanel* parameters = controlsDock_->parameters();
  connectFitService(fitService_, *parameters);
  connectCalibrationStore(calibrationStore_, *parameters);
  connect(&fitService_, &FitService::fitted, this, &MainWindow::onFitted);
  connectPhysicsFitService(
      physicsFitService_, *controlsDock_->physicsFit(), [this, parameters](const model::Grid& g) {
        // The box asks only while a physics bench is connected.
        const device::BenchModel b = physicsBench_.value_or(*device::benchPreset("physics"));
        return PhysicsFitService::Request{device::benchParams(parameters->params(), b), b.physics,
                                          g};
      });
  connect(parameters, &widgets::ParametersPanel::paramsChanged, &wiring_,
          [this](const model::Params& p) { onParamsChanged(p); });
  connect(controlsDock_->manual(), &widgets::ManualPanel::inputChanged, &controller_,
          &HandController::setManualTargets);
  connect(controlsDock_->connection(), &widgets::ConnectionPanel::connectRequested, &wiring_,
          [this](const widgets::ConnectionChoice& c) { connectChoice(c); });
  connect(controlsDock_->connection(), &widgets::ConnectionPanel::disconnectRequested, &controller_,
          &HandController::disconnectHand);
  connect(view_, &widgets::ClothView::frameShown, linkStatus_,
          [this] { linkStatus_->setFrameMs(view_->lastFrameMs()); });
  // The Experiments tab's sweeps go under the app's data folder, one folder per sweep.
  controlsDock_->sweep()->setOutputFolder(
      QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
          .filePath(QStringLiteral("sweeps")));
  connectSweepService(sweepService_, *controlsDock_->sweep(), [this](const widgets::SweepStart&) {
    SweepLaunch launch;
    launch.params = controlsDock_->parameters()->params();
    launch.dir = QDir(controlsDock_->sweep()->outputFolder())
                     .filePath(QStringLiteral("sweep-") +
                               QDateTime::currentDateTimeUtc().toString(
                                   QStringLiteral("yyyyMMdd-HHmmss")));
    return launch;
  });
}

void MainWindow::buildMenus() {
  menus_ = new MainMenus(menuBar(), this);
  const MainMenus::Actions& a = menus_->actions();
  identification_ = std::make_unique<IdentificationBinding>(
      *this, *launcher_, a, *planningModel_, *message_, [this] {
        return options_.recordDir.empty() ? settings_.recordDir()
                                          : QString::fromStdString(options_.recordDir);
      });
  connect(a.open, &QAction::triggered, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Open session"), settings_.recordDir());
    if (!dir.isEmpty()) openSession(dir);
  });
  connect(a.exportCsv, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export plots"), QStringLiteral("plots.csv"), tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    QString error = timePlots_->exportCsv(path);
    if (error.isEmpty()) error = orbitPlot_->exportCsv(path + QStringLiteral(".orbit.csv"));
    message_->setText(error.isEmpty() ? tr("Exported %1").arg(path) : error);
  });
  connect(a.screenshot, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save 3-D view"), QStringLiteral("ballcloth.png"), tr("PNG (*.png)"));
    if (!path.isEmpty() && !view_->saveScreenshot(path))
      message_->setText(tr("Could not write %1").arg(path));
  });
  connect(a.quit, &QAction::triggered, this, &MainWindow::close);
  connect(a.connectSim, &QAction::triggered, &wiring_, [this] { connectSimulated(); });
  connect(a.disconnect, &QAction::triggered, &controller_, &HandController::disconnectHand);
  connect(a.start, &QAction::triggered, &wiring_, [this] { requestStart(); });
  connect(a.stop, &QAction::triggered, &controller_, &HandController::stopRun);
  connect(a.estop, &QAction::triggered, &controller_, &HandController::emergencyStop);
  connect(a.resetView, &QAction::triggered, view_, &widgets::ClothView::resetView);
  connect(a.viewFront, &QAction::triggered, view_, &widgets::ClothView::viewFromFront);
  connect(a.viewTop, &QAction::triggered, view_, &widgets::ClothView::viewFromTop);
  connect(a.viewSide, &QAction::triggered, view_, &widgets::ClothView::viewFromSide);
  connect(a.pausePlots, &QAction::triggered, this, [this] {
    const bool paused = !timePlots_->isPaused();
    timePlots_->setPaused(paused);
    orbitPlot_->setPaused(paused);
  });
  connect(a.playPause, &QAction::triggered, &controller_, [this] {
    if (auto* r = controller_.playback()) r->playing() ? r->pause() : r->play();
  });
  connect(a.about, &QAction::triggered, this, [this] { showAboutDialog(this); });
  using widgets::BenchSetupWizard;
  connect(a.benchSetup, &QAction::triggered, this, [this] { openBenchSetup(BenchSetupWizard::kPortsPage); });
  connect(a.benchPorts, &QAction::triggered, this, [this] { openBenchSetup(BenchSetupWizard::kPortsPage); });
  connect(a.benchServos, &QAction::triggered, this, [this] { openBenchSetup(BenchSetupWizard::kServosPage); });
  connect(a.benchZero, &QAction::triggered, this, [this] { openBenchSetup(BenchSetupWizard::kZeroPage); });
  connect(a.benchImu, &QAction::triggered, this, [this] { openBenchSetup(BenchSetupWizard::kImuPage); });
  connect(a.benchSaveProfile, &QAction::triggered, this,
          [this] { openBenchSetup(BenchSetupWizard::kSaveProfilePage); });
  connect(a.benchOpenProfile, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open bench profile"), profiles_->path(), tr("Bench profiles (*.json)"));
    if (!path.isEmpty()) {
      profiles_->open(path, ProfilePorts::kReplace, ProfileController::Then::kConnectBench);
    }
  });
}

void MainWindow::openBenchSetup(int pageId) {
  if (benchWizard_ == nullptr) {
    const QString path = profiles_->path().isEmpty()
                             ? widgets::BenchSetupWizard::defaultProfilePath()
                             : profiles_->path();
    benchWizard_ = new widgets::BenchSetupWizard(profiles_->benchContext(), path, this);
    // A saved profile is the one in use from then on, and the one opened at the next start.
    connect(benchWizard_, &widgets::BenchSetupWizard::profileSaved, &wiring_,
            [this](const QString& saved) {
              profiles_->open(saved, ProfilePorts::kReplace, ProfileController::Then::kNothing);
            });
    connect(benchWizard_, &widgets::BenchSetupWizard::portsReleased, &wiring_, [this] {
      if (!connectAfterSetup_) return;
      const widgets::ConnectionChoice choice = *connectAfterSetup_;
      connectAfterSetup_.reset();
      connectChoice(choice);
    });
  }
  benchWizard_->openAt(pageId);
}

void MainWindow::connectChoice(const widgets::ConnectionChoice& choice) {
  settings_.setConnection(choice);
  physicsBench_.reset();
  if (choice.kind == device::HandKind::kSimulated &&
      choice.bench.plant == device::PlantKind::kPhysics) {
    physicsBench_ = choice.bench;
  }
  controlsDock_->physicsFit()->setAvailable(physicsBench_.has_value());
  // The bench's ports may still be open in a set-up page (or a page's step): they are freed first,
  // and the hand connects once they are.
  if (choice.kind == device::HandKind::kSerial && benchWizard_ != nullptr &&
      benchWizard_->holdsPorts()) {
    connectAfterSetup_ = choice;
    message_->setText(tr("Waiting for the Bench set-up to free the ports…"));
    benchWizard_->releasePorts();
    return;
  }
  connectAfterSetup_.reset();
  message_->setText(tr("Connecting…"));
  controller_.connectHand(handOptions(choice));
}

void MainWindow::connectSimulated() {
  if (const QString e = controlsDock_->connection()->benchEditor()->error(); !e.isEmpty()) {
    message_->setText(e);  // the field keeps what was typed for the operator to correct
    return;
  }
  widgets::ConnectionChoice c = controlsDock_->connection()->choice();
  c.kind = device::HandKind::kSimulated;
  controlsDock_->connection()->setChoice(c);
  connectChoice(c);
}

void MainWindow::openSession(const QString& dir) {
  device::HandOptions o;
  o.kind = device::HandKind::kReplay;
  o.replayDir = dir.toStdString();
  message_->setText(tr("Opening %1…").arg(dir));
  controller_.connectHand(o);
}

device::HandOptions MainWindow::handOptions(const widgets::ConnectionChoice& choice) const {
  device::HandOptions o;
  o.kind = choice.kind;
  o.serial = choice.serial;
  o.calibration = controlsDock_->parameters()->calibration();
  o.imuCorrection = profiles_->imuCorrection();
  o.params = controlsDock_->parameters()->params();
  o.simulated.params = o.params;
  // The simulated bench from the connection panel; --bench measures the GUI at its own IMU rate.
  device::BenchModel bench = choice.bench;
  if (options_.bench) bench.imuRateHz = kBenchImuHz;
  device::applyBenchModel(bench, o.simulated);
  return o;
}

const std::optional<model::LinearMap>& MainWindow::linearMap() const {
  return launcher_->linearMap();
}

QString MainWindow::statusMessage() const { return message_->text(); }

MainWindow::Mode MainWindow::mode() const { return controlsDock_->mode(); }

void MainWindow::setMode(Mode m) { controlsDock_->setMode(m); }

void MainWindow::requestStart() { hand_->requestStart(); }

void MainWindow::onParamsChanged(const model::Params& p) {
  settings_.setParams(p);
  launcher_->setLinearMap(std::nullopt);
  controlsDock_->spin()->setLinearMap(model::LinearMap{0.0, model::idealB()},
                                      p.R);  // waits for the new fit
  controlsDock_->manual()->setParams(p);
  controlsDock_->spin()->setParams(p);  // the exact inverse needs the whole geometry
  router_->setParams(p);
  // The simulated ball must sit on the same geometry; a replay keeps what was recorded.
  if (controller_.remakeForGeometry(p)) message_->setText(tr("Connecting…"));
}

void MainWindow::onFitted(const model::LinearFit& fit, const model::Params& p) {
  if (!fit.ok) {
    QString why = widgets::ModelText::fitStatus(fit);
    if (fit.status == model::FitStatus::kInvalidParams) why = widgets::ModelText::params(p);
    message_->setText(tr("The linear fit failed: %1").arg(why));
    return;
  }
  // The spin panel replans (and the router shows the plan) before a waiting run takes the map.
  controlsDock_->spin()->setLinearMap(fit.map, p.R);
  launcher_->setLinearMap(fit.map);
}

void MainWindow::fitToScreen() {
  const QScreen* s = screen();
  if (s == nullptr) return;
  const QRect g = geometry();
  const QRect f = frameGeometry();
  const QMargins frame(g.left() - f.left(), g.top() - f.top(), f.right() - g.right(),
                       f.bottom() - g.bottom());
  const QRect fitted = fitWindowToScreen(g, frame, s->availableGeometry(), minimumSizeHint());
  if (fitted == g) return;
  // Before the first show an unplaced window is only resized: the window manager places it.
  if (isVisible() || testAttribute(Qt::WA_Moved)) {
    setGeometry(fitted);
  } else {
    resize(fitted.size());
  }
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (fittedOnShow_) return;
  fittedOnShow_ = true;
  // The frame margins are known once the window manager has framed the window.
  QTimer::singleShot(0, this, &MainWindow::fitToScreen);
}

void MainWindow::saveLayout() {
  settings_.setWindowLayout(saveGeometry(), saveState());
  // A view without OpenGL has no camera to keep: the saved one stays for the next start.
  if (view_->renderError().isEmpty()) settings_.setCameraPose(view_->cameraPose());
  settings_.sync();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!closing_) {
    closing_ = true;
    saveLayout();
    if (benchWizard_ != nullptr) benchWizard_->close();  // frees its ports
  }
  if (controller_.isConnected() || controller_.isConnecting() || controller_.isDisconnecting()) {
    // The run ends (its recording closes cleanly) and the hand disconnects on the device thread;
    // the window, with its emergency stop, stays until then.
    if (controller_.isConnected() || controller_.isConnecting()) controller_.disconnectHand();
    message_->setText(tr("Closing: ending the run and letting the hand go…"));
    event->ignore();
    return;
  }
  event->accept();
  emit closed();
}

void MainWindow::retranslate() {
  setWindowTitle(tr("ballcloth — ball on cloth bench"));
  timelineDock_->setWindowTitle(tr("Replay"));
  menus_->retranslate();
  identification_->retranslate();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

}  // namespace ballcloth::gui
