#pragma once

#include "planning/camera_model.h"
#include "planning/node.h"
#include "planning/node_insertion.h"

#include <QString>
#include <QVariantMap>

#include <vector>

namespace geocover::document {

/// One saved (or previewed) set of viewpoints: what started it and the nodes it produced.
struct ViewpointSet {
    QString name;
    geometry::Vec3 startPosition = geometry::Vec3::Zero();
    double startAngleDeg = 0.0;
    QString criterionId;
    QVariantMap criterionParameters;
    std::vector<planning::Node> nodes;
    planning::InsertionStats stats;
};

/// A viewpoint plan: the camera and the sets, as `geocover-cli plan` writes it
/// (docs/file-formats.md).
struct Plan {
    QString meshFile;
    planning::CameraModel camera;
    /// The side the viewpoints look at: opposite to the face normals (`--flip-side`). Coverage
    /// of the plan evaluates that side.
    bool outerSideFlipped = false;
    std::vector<ViewpointSet> sets;

    std::size_t nodeCount() const;
    /// Every node's viewpoint, set by set, in order.
    std::vector<planning::ViewpointPose> viewpoints() const;
    /// Every node's position on the panel, for the near-saved rule.
    std::vector<geometry::Vec3> nodePositions() const;
};

} // namespace geocover::document
