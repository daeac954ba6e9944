#pragma once

#include <string>

namespace geocover::planning {

/// The accepted range of each camera parameter: CameraModel::validate(), the plan and project
/// readers and the GUI's fields all use these.
namespace camera_limits {
inline constexpr int kMinPx = 1;
inline constexpr int kMaxPx = 100000;
inline constexpr double kMinVfovDeg = 0.1;
inline constexpr double kMaxVfovDeg = 170.0;
inline constexpr double kMinStandoffMm = 1.0;
inline constexpr double kMaxStandoffMm = 1e5;
inline constexpr double kMinProjectionFactor = 0.05; ///< pf
inline constexpr double kMaxProjectionFactor = 10.0;
/// One pf step of the GUI's + / − and Document::stepProjectionFactor.
inline constexpr double kProjectionFactorStep = 0.05;
} // namespace camera_limits

/// The inspection camera (docs/design.md, paper Table 2): a pinhole with a fixed stand-off.
struct CameraModel {
    int widthPx = 1280;
    int heightPx = 738;
    double vfovDeg = 18.0;        ///< vertical field of view
    double standoffMm = 300.0;    ///< d0: viewpoint = node + d0 · n
    double projectionFactor = 1.1; ///< pf: > 1 leaves gaps between footprints, < 1 overlaps

    /// Horizontal field of view from the pinhole relation tan(h/2) = tan(v/2)·w/h.
    double hfovDeg() const;
    /// ph = 2·pf·d0·tan(hfov/2): the geodesic step between horizontal neighbours.
    double stepHorizontalMm() const;
    /// pv = 2·pf·d0·tan(vfov/2): the geodesic step between vertical neighbours.
    double stepVerticalMm() const;
    /// Footprint of one image on a flat surface at d0 (pf = 1), width × height in mm.
    double footprintWidthMm() const;
    double footprintHeightMm() const;

    /// Throws InputError naming the first parameter out of its range.
    void validate() const;

    bool operator==(const CameraModel&) const = default;
};

} // namespace geocover::planning
