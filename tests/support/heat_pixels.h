#pragma once

// Heat-map colours read back from a shaded picture, for the tests that compare the report's
// Qt 3D pictures with its software ones: lighting scales a colour but keeps its red, green and
// blue shares, so a pixel's heat class is told by its chromaticity, not its exact value.
#include "planning/coverage.h"

#include <QImage>
#include <QRect>
#include <QRgb>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace geocover::testing {

/// Which of `classes` the pixel shows (its index), or -1 for anything too dark (lines, labels,
/// a frame that did not render) or too grey (the white background, the grey of "outside the
/// zone", which chromaticity cannot tell from white or black) to tell.
template <std::size_t N>
int chromaticityClass(QRgb p, const std::array<planning::HeatClass, N>& classes) {
    const int r = qRed(p), g = qGreen(p), b = qBlue(p);
    const double sum = r + g + b;
    if (sum < 90 || std::max({r, g, b}) - std::min({r, g, b}) < 20)
        return -1;
    for (std::size_t k = 0; k < N; ++k) {
        const auto c = planning::heatmapColour(classes[k]);
        const double ref = c[0] + c[1] + c[2];
        if (ref > 0 && std::abs(r / sum - c[0] / ref) < 0.035 &&
            std::abs(g / sum - c[1] / ref) < 0.035 && std::abs(b / sum - c[2] / ref) < 0.035)
            return static_cast<int>(k);
    }
    return -1;
}

/// A picture's pixels counted by heat class.
template <std::size_t N> struct HeatCensus {
    std::array<int, N> pixels{}; ///< by index into the classes asked for
    int total = 0;               ///< pixels of any class
    int black = 0;               ///< r + g + b < 60 (lines, or a frame that did not render)
    QRect silhouette;            ///< the bounding box of everything that is not white
};

template <std::size_t N>
HeatCensus<N> heatCensus(const QImage& image, const std::array<planning::HeatClass, N>& classes) {
    HeatCensus<N> c;
    int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::min({qRed(p), qGreen(p), qBlue(p)}) < 235) {
                x0 = std::min(x0, x), x1 = std::max(x1, x);
                y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
            if (qRed(p) + qGreen(p) + qBlue(p) < 60)
                ++c.black;
            if (const int k = chromaticityClass(p, classes); k >= 0)
                ++c.pixels[static_cast<std::size_t>(k)], ++c.total;
        }
    c.silhouette = QRect(QPoint(x0, y0), QPoint(x1, y1));
    return c;
}

} // namespace geocover::testing
