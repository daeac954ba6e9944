#include "planning/camera_model.h"

#include "geometry/error.h"

#include <cmath>
#include <numbers>

namespace geocover::planning {
namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

void requireRange(double value, double lo, double hi, const char* name, const char* unit) {
    if (!(value >= lo && value <= hi))
        throw InputError(std::string("camera parameter '") + name + "' = " + std::to_string(value) +
                         " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "] " + unit);
}

} // namespace

double CameraModel::hfovDeg() const {
    const double half = std::atan(std::tan(radians(vfovDeg) / 2.0) * widthPx / heightPx);
    return 2.0 * half * 180.0 / std::numbers::pi;
}

double CameraModel::footprintWidthMm() const {
    return 2.0 * standoffMm * std::tan(radians(hfovDeg()) / 2.0);
}

double CameraModel::footprintHeightMm() const {
    return 2.0 * standoffMm * std::tan(radians(vfovDeg) / 2.0);
}

double CameraModel::stepHorizontalMm() const { return projectionFactor * footprintWidthMm(); }
double CameraModel::stepVerticalMm() const { return projectionFactor * footprintHeightMm(); }

void CameraModel::validate() const {
    using namespace camera_limits;
    requireRange(widthPx, kMinPx, kMaxPx, "width", "px");
    requireRange(heightPx, kMinPx, kMaxPx, "height", "px");
    requireRange(vfovDeg, kMinVfovDeg, kMaxVfovDeg, "vfov", "deg");
    requireRange(hfovDeg(), 0.1, 179.0, "hfov (from vfov and the aspect ratio)", "deg");
    requireRange(standoffMm, kMinStandoffMm, kMaxStandoffMm, "d0", "mm");
    requireRange(projectionFactor, kMinProjectionFactor, kMaxProjectionFactor, "pf", "");
}

} // namespace geocover::planning
