// Frame-rate figures of the GUI's views: a 1280x800 window with the 3-D ClothView beside the orbit
// plot and the time plots, fed like the live GUI: 200 Hz samples arrive, and every 20 ms (the GUI's
// poll) the new batch is appended to the plots, the ball moves to the next equilibrium of a spin
// input, rotates, the orbits grow, and the window repaints. Prints rates, time percentiles and the
// longest poll.
// Not a unit test: run under Xvfb, e.g.
//   xvfb-run -a -s "-screen 0 1920x1080x24" ballcloth-view-bench [seconds [all|view|plots [scale [window.png]]]]
// "view" and "plots" hide the other half of the window, to see what each costs. ClothView renders
// on its own thread (VtkThreadHost), so "UI polls" count the UI thread's loop and "3-D frames" the
// render thread's. scale is the 3-D view's render scale (default 1); window.png saves the last
// frame.
#include <QApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QSplitter>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <cstdio>
#include <ctime>
#include <vector>

#include "model/equilibrium_solver.h"
#include "widgets/view3d/cloth_view.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/plots/plot_sample.h"
#include "widgets/plots/time_plots.h"

using namespace ballcloth;

namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

// CPU time of the whole process (all threads, so llvmpipe's render threads count too), ms. Under a
// loaded machine wall time per frame says little; CPU time per frame says what the views cost.
double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const std::string mode = argc > 2 ? argv[2] : "all";
  const double scale = argc > 3 ? std::atof(argv[3]) : 1.0;
  const bool showView = mode != "plots";
  const bool showPlots = mode == "all" || mode == "plots";
  if (!(seconds > 0) || (mode != "all" && mode != "view" && mode != "plots") ||
      !(scale >= 0.25 && scale <= 1.0)) {
    std::fprintf(stderr,
                 "usage: ballcloth-view-bench [seconds > 0 [all|view|plots "
                 "[scale 0.25..1 [window.png]]]]\n");
    return 2;
  }

  // Equilibria along a spin input u(t) = P (cos(2 pi f t + 5pi/6), cos(2 pi f t + 7pi/6)), solved
  // up front: the bench measures drawing, not solving.
  const model::Params params;
  const model::EquilibriumSolver solver(params);
  const double fHz = 0.5, pMm = 12.0;
  const int kSteps = 120;
  std::vector<model::Equilibrium> eqs;
  model::Equilibrium warm = solver.solve({0, 0});
  for (int i = 0; i < kSteps; ++i) {
    const double ph = 2 * M_PI * i / kSteps;
    const Eigen::Vector2d u(pMm * std::cos(ph + 5 * M_PI / 6), pMm * std::cos(ph + 7 * M_PI / 6));
    model::Equilibrium eq = solver.solve(u, warm);
    if (!eq.ok()) {
      std::fprintf(stderr, "no equilibrium at u = (%g, %g): %s\n", u.x(), u.y(), eq.reason.c_str());
      return 1;
    }
    warm = eq;
    eqs.push_back(std::move(eq));
  }

  QWidget window;
  auto* layout = new QHBoxLayout(&window);
  auto* view = new widgets::ClothView;
  view->setBallRadius(params.R);
  view->setRenderScale(scale);
  QWidget* shown = view;
  auto* orbit = new widgets::OrbitPlot;
  auto* plots = new widgets::TimePlots;
  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(orbit);
  right->addWidget(plots);
  layout->addWidget(shown, 3);
  layout->addWidget(right, 2);
  shown->setVisible(showView);
  right->setVisible(showPlots);
  window.resize(1280, 800);
  window.show();
  app.processEvents();

  std::vector<double> frameMs, renderMs, cpuMs, updateMs, paintMs;
  std::vector<Eigen::Vector2d> refTrail, measTrail;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  QElapsedTimer clock;
  clock.start();
  double fedS = 0.0;
  long samples = 0;
  constexpr qint64 kPollNs = 20'000'000;
  while (clock.nsecsElapsed() * 1e-9 < seconds) {
    QElapsedTimer frame;
    frame.start();
    const double cpu0 = processCpuMs();
    // Every 5 ms sample that has come due since the last frame, as one batch (as the GUI does).
    const double now = clock.nsecsElapsed() * 1e-9;
    std::vector<widgets::PlotSample> batch;
    for (; fedS + 0.005 <= now; fedS += 0.005) {
      widgets::PlotSample s;
      s.tS = fedS;
      const double w = 2 * M_PI * fHz * fedS;
      s.XcrMm = {10 * std::cos(w), -10 * std::sin(w)};
      s.XceMm = 0.85 * s.XcrMm + Eigen::Vector2d(0.3 * std::sin(7 * w), 0.2);
      s.spinTargetDegPerS = 30.0;
      s.spinDegPerS = 22.0 + 3.0 * std::sin(3 * w);
      s.eulerDeg = {5 * std::sin(w), 5 * std::cos(w), std::fmod(22.0 * fedS, 360.0) - 180.0};
      batch.push_back(s);
      refTrail.push_back(s.XcrMm);
      measTrail.push_back(s.XceMm);
    }
    samples += static_cast<long>(batch.size());
    orbit->appendSamples(batch);
    plots->appendSamples(batch);
    const std::size_t keep = 600;  // 3 s of trail on the cloth
    if (refTrail.size() > keep) refTrail.erase(refTrail.begin(), refTrail.end() - keep);
    if (measTrail.size() > keep) measTrail.erase(measTrail.begin(), measTrail.end() - keep);
    const int step = static_cast<int>(std::fmod(now * fHz, 1.0) * kSteps) % kSteps;
    q = Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.2, 0.1, 1).normalized())) * q;
    view->setEquilibrium(eqs[step]);
    view->setBallOrientation(q);
    view->setReferenceOrbit(refTrail);
    view->setMeasuredOrbit(measTrail);
    updateMs.push_back(frame.nsecsElapsed() * 1e-6);
    window.repaint();  // synchronous: the frame is on screen when this returns
    app.processEvents();
    frameMs.push_back(frame.nsecsElapsed() * 1e-6);
    paintMs.push_back(frameMs.back() - updateMs.back());
    cpuMs.push_back(processCpuMs() - cpu0);
    renderMs.push_back(view->lastFrameMs());
    // The GUI polls the hand every 20 ms; keep handling events until the next poll is due.
    while (frame.nsecsElapsed() < kPollNs) {
      app.processEvents();
      QThread::usleep(500);
    }
  }
  const double total = clock.nsecsElapsed() * 1e-9;
  if (argc > 4 && !window.grab().save(QString::fromLocal8Bit(argv[4]))) {
    std::fprintf(stderr, "cannot write %s\n", argv[4]);
  }
  std::printf("ballcloth-view-bench (%s, render scale %.2f): 1280x800 window, 3-D view %dx%d, "
              "plots %dx%d\n",
              mode.c_str(), scale, shown->isVisible() ? shown->width() : 0,
              shown->isVisible() ? shown->height() : 0, right->isVisible() ? right->width() : 0,
              right->isVisible() ? right->height() : 0);
  std::printf("UI polls %zu in %.2f s: %.1f per s; %ld samples fed (%.0f Hz)\n", frameMs.size(),
              total, frameMs.size() / total, samples, samples / total);
  std::printf("3-D frames on the render thread: %llu, %.1f fps (capped at %.0f)\n",
              static_cast<unsigned long long>(view->framesRendered()),
              view->framesRendered() / total, view->maxFps());
  std::printf("UI work per poll (update + synchronous repaint) ms: p50 %.1f  p90 %.1f  p99 %.1f  max %.1f\n", percentile(frameMs, 0.5),
              percentile(frameMs, 0.9), percentile(frameMs, 0.99), percentile(frameMs, 1.0));
  std::printf("  of which data+scene update ms: p50 %.1f  p90 %.1f; repaint ms: p50 %.1f  p90 %.1f\n",
              percentile(updateMs, 0.5), percentile(updateMs, 0.9), percentile(paintMs, 0.5),
              percentile(paintMs, 0.9));
  std::printf("process CPU ms per frame: p50 %.1f  p90 %.1f  p99 %.1f\n", percentile(cpuMs, 0.5),
              percentile(cpuMs, 0.9), percentile(cpuMs, 0.99));
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) std::printf("machine load average (1 min): %.1f\n", load[0]);
  std::printf("VTK frame ms (changes+render+read-back, sampled each poll): p50 %.1f  p90 %.1f  "
              "p95 %.1f  p99 %.1f\n",
              percentile(renderMs, 0.5), percentile(renderMs, 0.9), percentile(renderMs, 0.95),
              percentile(renderMs, 0.99));
  return 0;
}
