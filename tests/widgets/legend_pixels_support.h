// Pixel checks shared by the plot tests: how many pixels of a rectangle have exactly a colour.
#pragma once

#include <QColor>
#include <QImage>
#include <QRectF>

namespace ballcloth::widgets::testing {

int pixelsOfColour(const QImage& image, const QRectF& rect, const QColor& colour);

}  // namespace ballcloth::widgets::testing
