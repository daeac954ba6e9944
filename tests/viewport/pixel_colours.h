#pragma once

// Colour classes of rendered pixels, shared by the viewport's and the main window's rendering
// tests: thresholds loose enough for Mesa's shading and anti-aliasing, tight enough that a
// black, blank or wrongly coloured frame fails.

#include <QColor>
#include <QImage>
#include <QPointF>
#include <algorithm>
#include <cstddef>
#include <functional>

namespace geocover::viewport::test {

struct Colour {
    double r, g, b;
    double min() const { return std::min({r, g, b}); }
    double max() const { return std::max({r, g, b}); }
};

inline Colour at(const QImage& image, int x, int y) {
    const QColor c =
        image.pixelColor(std::clamp(x, 0, image.width() - 1), std::clamp(y, 0, image.height() - 1));
    return {c.redF(), c.greenF(), c.blueF()};
}

inline bool isCyan(const Colour& c) {
    return c.g > 0.55 && c.b > 0.55 && c.r < 0.35;
}
inline bool isGreen(const Colour& c) {
    return c.g > 0.6 && c.r < 0.45 && c.b < 0.5;
}
inline bool isYellow(const Colour& c) {
    return c.r > 0.75 && c.g > 0.6 && c.b < 0.35;
}
inline bool isRed(const Colour& c) {
    return c.r > 0.7 && c.g < 0.3 && c.b < 0.3;
}
inline bool isBlue(const Colour& c) {
    return c.b > c.r + 0.15 && c.b > c.g + 0.05;
}
inline bool isWhitish(const Colour& c) {
    return c.min() > 0.6;
}
inline bool isOrange(const Colour& c) {
    return c.r > 0.75 && c.g > 0.25 && c.g < 0.6 && c.b < 0.2;
}
/// Orange as a shaded arrow head shows it (darker on its flanks).
inline bool isShadedOrange(const Colour& c) {
    return c.r > 0.45 && c.r > 1.5 * c.g && c.g > c.b + 0.08;
}
/// The robot's orange links under Qt 3D's shading (dark flanks included).
inline bool isRobotOrange(const Colour& c) {
    return c.r > 0.45 && c.r > 1.6 * c.g && c.g > c.b + 0.08;
}
inline bool isMagenta(const Colour& c) {
    return c.r > 0.75 && c.b > 0.6 && c.g < 0.45;
}
inline bool isNeutralGrey(const Colour& c) {
    return c.max() - c.min() < 0.08 && c.min() > 0.2 && c.max() < 0.97;
}

inline std::size_t count(const QImage& image, const std::function<bool(const Colour&)>& test) {
    std::size_t n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += test(at(image, x, y)) ? 1 : 0;
    return n;
}

/// Whether a pixel within `radius` of p passes the test.
inline bool near(const QImage& image, QPointF p, int radius,
                 const std::function<bool(const Colour&)>& test) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (test(at(image, int(p.x()) + dx, int(p.y()) + dy)))
                return true;
    return false;
}

} // namespace geocover::viewport::test
