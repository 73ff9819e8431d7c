#include "legend_pixels_support.h"

namespace ballcloth::widgets::testing {

int pixelsOfColour(const QImage& image, const QRectF& rect, const QColor& colour) {
  const QRect r = rect.toAlignedRect().intersected(image.rect());
  const QRgb want = colour.rgb();
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y) {
    for (int x = r.left(); x <= r.right(); ++x)
      n += (image.pixel(x, y) & 0xffffff) == (want & 0xffffff) ? 1 : 0;
  }
  return n;
}

}  // namespace ballcloth::widgets::testing
