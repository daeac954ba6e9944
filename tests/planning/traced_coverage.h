#pragma once

// The samples a pose sees by the rules of evaluateCoverage, tested one by one against every
// sample with each occlusion ray traced: the reference coverage's culling and its proof that a
// panel hides nothing (CoverageModel::occlusionFree) are checked against.

#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "planning/camera_model.h"
#include "planning/coverage_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace geocover::testing {

inline std::vector<std::uint32_t> tracedVisible(const planning::CoverageModel& model,
                                                const planning::ViewpointPose& pose) {
    using geometry::Vec3;
    constexpr double kDeg = std::numbers::pi / 180.0;
    const planning::CameraModel& cam = model.camera();
    const double tanH = std::tan(cam.hfovDeg() * kDeg / 2), tanV = std::tan(cam.vfovDeg * kDeg / 2);
    const double tol = model.options().depthTolerance;
    const double zMin = (1 - tol) * cam.standoffMm, zMax = (1 + tol) * cam.standoffMm;
    const double cosMax = std::cos(model.options().maxIncidenceDeg * kDeg);
    // CoverageModel's ray offset: 1e-5 of the scene's diagonal.
    const double offset = 1e-5 * std::max(model.mesh().bounds().diagonal(), 1e-3);
    std::vector<std::uint32_t> seen;
    for (std::uint32_t i = 0; i < model.sampleCount(); ++i) {
        const Vec3 v = model.samplePoint(i) - pose.position;
        const double z = v.dot(pose.axis);
        if (z < zMin || z > zMax || std::abs(v.dot(pose.right)) > z * tanH ||
            std::abs(v.dot(pose.up)) > z * tanV)
            continue;
        const double facing = -model.sampleNormal(i).dot(v);
        if (!(facing > 0.0) || facing < cosMax * v.norm())
            continue;
        if (!model.mesh().rayCaster().occluded(model.samplePoint(i), -v, 1.0, offset / v.norm()))
            seen.push_back(i);
    }
    return seen;
}

} // namespace geocover::testing
