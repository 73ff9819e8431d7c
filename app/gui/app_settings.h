// What the GUI remembers between sessions (QSettings, INI format): the geometry, the chosen
// connection, the last spin and orbit requests, the recording folder, the language, the window
// layout and the 3-D view's camera. Tests give a file of their own so they never touch the user's settings.
#pragma once

#include <QByteArray>
#include <QString>
#include <memory>
#include <optional>

#include "model/orbit.h"
#include "model/params.h"
#include "widgets/view3d/cloth_view.h"
#include "widgets/panels/connection_panel.h"

class QSettings;

namespace ballcloth::gui {

class AppSettings {
 public:
  // Empty path: the user's settings file (~/.config/ballcloth/ballcloth.conf).
  explicit AppSettings(const QString& filePath = {});
  ~AppSettings();

  model::Params params() const;
  void setParams(const model::Params& p);
  widgets::ConnectionChoice connection() const;
  void setConnection(const widgets::ConnectionChoice& c);
  double spinDegPerS() const;
  double spinFHz() const;
  void setSpin(double degPerS, double fHz);
  model::Orbit orbit() const;
  void setOrbit(const model::Orbit& o);
  // Default: the "sessions" folder in the user's application data.
  QString recordDir() const;
  void setRecordDir(const QString& dir);
  // The bench profile last opened or saved; empty when there is none.
  QString benchProfilePath() const;
  void setBenchProfilePath(const QString& path);
  QString language() const;  // empty: the system locale
  void setLanguage(const QString& lang);
  QByteArray windowGeometry() const;
  QByteArray windowState() const;
  void setWindowLayout(const QByteArray& geometry, const QByteArray& state);
  // The 3-D view's camera; nothing when none was saved or the saved one is damaged.
  std::optional<widgets::ClothView::CameraPose> cameraPose() const;
  void setCameraPose(const widgets::ClothView::CameraPose& pose);

  void sync();
  QString fileName() const;

 private:
  std::unique_ptr<QSettings> s_;
};

}  // namespace ballcloth::gui
