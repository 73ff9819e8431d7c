// Placing a top-level window on a screen: the whole frame (title bar and borders included) inside
// the screen's available area, so no part of the window, its status bar least of all, hangs off a
// small screen (a 1024x640 projector at a demo) or off a monitor that is no longer attached.
#pragma once

#include <QMargins>
#include <QRect>
#include <QSize>

namespace ballcloth::gui {

// The client geometry (what QWidget::setGeometry takes) nearest to `geometry` whose frame, the
// client grown by `frame`, lies inside `available`: shrunk to fit (never below minimumSize), then
// moved in from any edge it crosses. A window whose minimum does not fit keeps its minimum and
// sits at the available area's top left.
QRect fitWindowToScreen(const QRect& geometry, const QMargins& frame, const QRect& available,
                        const QSize& minimumSize = QSize(0, 0));

}  // namespace ballcloth::gui
