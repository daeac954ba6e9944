#include "motion/collision_scene.h"

#include "collision_shapes.h"

#include <algorithm>
#include <cmath>

namespace geocover::motion {

using detail::ArmShape;
using detail::toFcl;

using PanelBvh = fcl::BVHModel<fcl::OBBRSSd>;

const char* obstacleName(Obstacle obstacle) {
    switch (obstacle) {
    case Obstacle::Panel:
        return "panel";
    case Obstacle::Floor:
        return "floor";
    case Obstacle::Link:
        return "link";
    case Obstacle::None:
        break;
    }
    return "none";
}

struct CollisionScene::Impl {
    robot::RobotModel model;
    CollisionOptions options;
    std::vector<ArmShape> shapes;
    std::shared_ptr<PanelBvh> panel;
    std::unique_ptr<fcl::CollisionObjectd> panelObject;
    std::vector<std::pair<std::size_t, std::size_t>> selfPairs;
    std::vector<std::pair<std::string, std::string>> exempt;

    /// Every shape's world pose at q.
    std::vector<RigidTransform> poses(const JointVector& q) const {
        const auto frames = robot::jointFrames(model, q);
        std::vector<RigidTransform> out;
        out.reserve(shapes.size());
        for (const ArmShape& s : shapes) {
            const RigidTransform frame =
                s.frame < 0 ? options.base
                            : options.base * frames[static_cast<std::size_t>(s.frame)];
            out.push_back(frame * s.origin);
        }
        return out;
    }

    /// A contact between two shapes: where (world) and how deep; nullopt when apart.
    static std::optional<std::pair<Vec3, double>> contact(const fcl::CollisionObjectd& a,
                                                          const fcl::CollisionObjectd& b) {
        fcl::CollisionRequestd request(4, true);
        fcl::CollisionResultd result;
        fcl::collide(&a, &b, request, result);
        if (!result.isCollision())
            return std::nullopt;
        Vec3 where = Vec3::Zero();
        double depth = 0.0;
        for (std::size_t k = 0; k < result.numContacts(); ++k) {
            const fcl::Contactd& c = result.getContact(k);
            if (k == 0 || c.penetration_depth > depth) {
                depth = c.penetration_depth;
                where = c.pos;
            }
        }
        return std::make_pair(where, std::max(0.0, depth));
    }

    /// base_link and link 1 stand on the base: they are not checked against the floor.
    bool floorChecked(std::size_t i) const {
        return shapes[i].frame > 0 || shapes[i].link == "camera";
    }

    bool touchesPanel(const std::shared_ptr<fcl::CollisionGeometryd>& geometry,
                      const RigidTransform& pose) const {
        const fcl::CollisionObjectd object(geometry, toFcl(pose));
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(panelObject.get(), &object, request, result);
        return result.isCollision();
    }

    /// Exact distance of one shape to the panel (capped at `range`) and the panel's point.
    std::pair<double, Vec3> panelDistance(const fcl::CollisionObjectd& object, double range) const {
        fcl::DistanceRequestd request(true);
        fcl::DistanceResultd result;
        result.min_distance = range;
        fcl::distance(panelObject.get(), &object, request, result);
        return {result.min_distance, Vec3(result.nearest_points[0])};
    }

    CollisionReport check(const std::vector<RigidTransform>& pose, bool measure,
                          bool withPanel) const;

    bool selfContact(const std::vector<RigidTransform>& pose, CollisionReport& report) const {
        for (const auto& [i, j] : selfPairs) {
            const fcl::CollisionObjectd a(shapes[i].geometry, toFcl(pose[i]));
            const fcl::CollisionObjectd b(shapes[j].geometry, toFcl(pose[j]));
            if (const auto c = contact(a, b)) {
                report.collision = true;
                report.link = shapes[i].link;
                report.obstacle = Obstacle::Link;
                report.otherLink = shapes[j].link;
                report.where = c->first;
                report.depthMm = c->second;
                return true;
            }
        }
        return false;
    }
};

CollisionScene::CollisionScene(const robot::RobotModel& model, const geometry::TriangleMesh& panel,
                               CollisionOptions options)
    : m_impl(std::make_unique<Impl>()) {
    Impl& d = *m_impl;
    d.model = model;
    d.options = options;
    d.shapes = detail::armShapes(model, options);
    if (!panel.empty()) {
        d.panel = std::make_shared<PanelBvh>();
        std::vector<fcl::Vector3d> points(panel.positions.begin(), panel.positions.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(panel.triangles.size());
        for (const geometry::Triangle& t : panel.triangles)
            triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                                   static_cast<std::size_t>(t[2]));
        d.panel->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
        d.panel->addSubModel(points, triangles);
        d.panel->endModel();
        d.panelObject = std::make_unique<fcl::CollisionObjectd>(d.panel);
    }
    if (!options.selfCollision)
        return;
    // Adjacent links (frames one joint apart) always touch at their joint; pairs whose coarse
    // shapes already overlap at q = 0 would report a collision in every pose (as MoveIt's
    // "default" disabled pairs).
    const std::vector<RigidTransform> zero = d.poses(JointVector{});
    for (std::size_t i = 0; i < d.shapes.size(); ++i)
        for (std::size_t j = i + 1; j < d.shapes.size(); ++j) {
            if (std::abs(d.shapes[i].frame - d.shapes[j].frame) <= 1)
                continue;
            // The wrist's links (after joints 4, 5, 6) sit around one point: their coarse shapes
            // overlap whenever joint 5 bends, which its own limits keep safe on the arm.
            if (d.shapes[i].frame >= 3 && d.shapes[j].frame >= 3 && d.shapes[i].link != "camera" &&
                d.shapes[j].link != "camera")
                continue;
            const fcl::CollisionObjectd a(d.shapes[i].geometry, toFcl(zero[i]));
            const fcl::CollisionObjectd b(d.shapes[j].geometry, toFcl(zero[j]));
            if (Impl::contact(a, b))
                d.exempt.emplace_back(d.shapes[i].link, d.shapes[j].link);
            else
                d.selfPairs.emplace_back(i, j);
        }
}

CollisionScene::~CollisionScene() = default;

const std::vector<std::pair<std::string, std::string>>& CollisionScene::exemptPairs() const {
    return m_impl->exempt;
}

const CollisionOptions& CollisionScene::options() const {
    return m_impl->options;
}

std::size_t CollisionScene::shapeCount() const {
    return m_impl->shapes.size();
}

bool CollisionScene::nearPanelOrFloor(const JointVector& q) const {
    const Impl& d = *m_impl;
    const std::vector<RigidTransform> pose = d.poses(q);
    for (std::size_t i = 0; i < d.shapes.size(); ++i) {
        if (d.floorChecked(i) &&
            detail::lowestZ(d.shapes[i], pose[i]) - d.options.floorZ < d.options.watchMm)
            return true;
        if (d.panelObject && d.touchesPanel(d.shapes[i].withWatch, pose[i]))
            return true;
    }
    return false;
}

CollisionReport CollisionScene::checkMeasuringNear(const JointVector& q) const {
    const Impl& d = *m_impl;
    const std::vector<RigidTransform> pose = d.poses(q);
    bool near = false;
    for (std::size_t i = 0; i < d.shapes.size() && d.panelObject && !near; ++i)
        near = d.touchesPanel(d.shapes[i].withWatch, pose[i]);
    return d.check(pose, near, near);
}

CollisionReport CollisionScene::check(const JointVector& q, bool measure) const {
    const Impl& d = *m_impl;
    return d.check(d.poses(q), measure, true);
}

CollisionReport CollisionScene::Impl::check(const std::vector<RigidTransform>& pose, bool measure,
                                            bool withPanel) const {
    const Impl& d = *this;
    CollisionReport report;
    const auto nearer = [&](double clearance, std::size_t shape, Obstacle what, const Vec3& at) {
        if (clearance >= report.minClearanceMm)
            return;
        report.minClearanceMm = std::max(0.0, clearance);
        report.link = d.shapes[shape].link;
        report.obstacle = what;
        report.where = at;
        report.depthMm = std::max(0.0, -clearance);
    };
    for (std::size_t i = 0; i < d.shapes.size() && d.options.withFloor; ++i)
        if (d.floorChecked(i)) {
            const Vec3 low = detail::lowestPoint(d.shapes[i], pose[i]);
            nearer(low.z() - d.options.floorZ, i, Obstacle::Floor, low);
        }
    bool panelHit = false;
    if (d.panelObject && withPanel) {
        // The wrist and the camera first: nearest the panel in an inspection pose.
        for (std::size_t k = d.shapes.size(); k-- > 0 && !panelHit;) {
            if (!d.touchesPanel(d.shapes[k].withMargin, pose[k]))
                continue;
            panelHit = true;
            const fcl::CollisionObjectd real(d.shapes[k].geometry, toFcl(pose[k]));
            if (const auto c = Impl::contact(*d.panelObject, real)) {
                nearer(-c->second, k, Obstacle::Panel, c->first);
            } else {
                // Within the margin, not touching: the distance is short, so quick to measure.
                const auto [distance, at] = d.panelDistance(real, d.options.measureRangeMm);
                nearer(distance, k, Obstacle::Panel, at);
            }
        }
        if (measure && !panelHit) {
            // One result for all shapes: its running minimum prunes the later traversals.
            fcl::DistanceRequestd request(true);
            fcl::DistanceResultd result;
            result.min_distance = std::min(d.options.measureRangeMm, report.minClearanceMm);
            std::size_t nearest = d.shapes.size();
            for (std::size_t k = d.shapes.size(); k-- > 0;) {
                const fcl::CollisionObjectd object(d.shapes[k].geometry, toFcl(pose[k]));
                const double before = result.min_distance;
                // Mesh first: FCL's native order, whose nearest_points[0] lies on the mesh.
                fcl::distance(d.panelObject.get(), &object, request, result);
                if (result.min_distance < before)
                    nearest = k;
            }
            if (nearest < d.shapes.size())
                nearer(result.min_distance, nearest, Obstacle::Panel,
                       Vec3(result.nearest_points[0]));
        }
    }
    report.measured = measure || panelHit;
    report.collision = report.minClearanceMm < d.options.marginMm;
    if (!report.collision && d.options.selfCollision) {
        CollisionReport self = report;
        if (d.selfContact(pose, self))
            report = self;
    }
    return report;
}

} // namespace geocover::motion
