#include "app/gui/screen_fit.h"

#include <algorithm>

namespace ballcloth::gui {

QRect fitWindowToScreen(const QRect& geometry, const QMargins& frame, const QRect& available,
                        const QSize& minimumSize) {
  const QSize room(available.width() - frame.left() - frame.right(),
                   available.height() - frame.top() - frame.bottom());
  const QSize size = geometry.size().boundedTo(room).expandedTo(minimumSize);
  // Frame position: kept where it is unless it crosses an edge; the top left wins over the bottom
  // right when the window is larger than the screen (its title bar and menus stay reachable).
  const QRect frameRect(geometry.topLeft() - QPoint(frame.left(), frame.top()),
                        size.grownBy(frame));
  int x = frameRect.left();
  int y = frameRect.top();
  x = std::max(std::min(x, available.right() + 1 - frameRect.width()), available.left());
  y = std::max(std::min(y, available.bottom() + 1 - frameRect.height()), available.top());
  return QRect(QPoint(x + frame.left(), y + frame.top()), size);
}

}  // namespace ballcloth::gui
