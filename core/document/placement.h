#pragma once

#include "geometry/mesh.h"
#include "planning/node.h"

#include <Eigen/Core>
#include <QString>
#include <optional>

namespace geocover::document {

/// Throws InputError (naming `what`) unless m is a finite rigid transform: an orthonormal
/// rotation with determinant +1 (tolerance 1e-6), a translation, last row 0 0 0 1.
void validatePlacement(const Eigen::Matrix4d& m, const QString& what = QStringLiteral("placement"));

/// p ↦ R·p + t.
geometry::Vec3 placePoint(const Eigen::Matrix4d& m, const geometry::Vec3& p);
/// v ↦ R·v (directions and normals; R is a rotation).
geometry::Vec3 placeDirection(const Eigen::Matrix4d& m, const geometry::Vec3& v);
/// The default start direction (docs/design.md): the world X axis seen from the panel frame;
/// nullopt for an unrotated panel, so node insertion falls back to Y where X is along the normal.
std::optional<geometry::Vec3> defaultStartDirection(const Eigen::Matrix4d& placement);
/// The node with its position, frame, viewpoint and geodesic moved into the placed frame.
planning::Node placeNode(const Eigen::Matrix4d& m, const planning::Node& node);
/// A rotation by `deg` about the world axis through `centre` (axis 0, 1, 2 = X, Y, Z), as a
/// placement to compose with the current one: turn the panel over, stand it up, ...
Eigen::Matrix4d rotationAbout(int axis, double deg, const geometry::Vec3& centre);
/// The translation that rests an axis-aligned box of the placed panel on z = 0, centred on
/// the world origin in x and y.
Eigen::Matrix4d restOnFloor(const geometry::Aabb& placedBounds);

} // namespace geocover::document
