#include "app/gui/profile_controller.h"

#include <utility>

#include "app/gui/app_settings.h"
#include "device/transport/port_list.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/setup/setup_profile.h"

namespace ballcloth::gui {

ProfileController::ProfileController(AppSettings& settings, Panels panels, QObject* parent)
    : QObject(parent),
      settings_(settings),
      panels_(panels),
      job_(
          [](const Request& r, widgets::TaskProgress&) {
            return openBenchProfile(r.path, r.base, device::listPorts(), r.ports);
          },
          [this](const Request& r, ProfileOpen open) { use(r, open); }) {}

void ProfileController::open(const QString& path, ProfilePorts ports, Then then,
                             bool quietIfMissing) {
  job_.request(Request{path, panels_.connection->choice(), ports, then, quietIfMissing});
}

void ProfileController::use(const Request& request, const ProfileOpen& open) {
  if (!open.opened) {
    if (!(open.missing && request.quietIfMissing)) emit message(open.error);
    emit done(panels_.connection->choice(), request.then, false);
    return;
  }
  const OpenedProfile& p = *open.opened;
  path_ = p.path;
  settings_.setBenchProfilePath(p.path);
  benchContext_ = widgets::contextFromProfile(p.profile);
  if (p.profile.imu) imuCorrection_ = p.profile.imu->correction;
  widgets::ParametersPanel* parameters = panels_.parameters;
  if (p.profile.calibration) parameters->setCalibration(*p.profile.calibration);
  if (p.profile.geometry) {
    model::Params geometry = parameters->params();
    geometry.a = p.hand.params.a;
    geometry.A = p.hand.params.A;
    geometry.R = p.hand.params.R;
    parameters->setParams(geometry);
  }
  widgets::ConnectionChoice choice = p.choice;
  if (request.then == Then::kConnectBench) choice.kind = device::HandKind::kSerial;
  panels_.connection->setChoice(choice);
  QString text = tr("Bench profile: %1").arg(p.path);
  if (!p.note.isEmpty()) text += QStringLiteral(" (") + p.note + QStringLiteral(")");
  emit message(text);
  emit done(choice, request.then, true);
}

}  // namespace ballcloth::gui
