// URDF → RobotModel through urdfdom (Debian liburdfdom-dev, no ROS).
#include "geometry/error.h"
#include "robot/robot_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

namespace geocover::robot {
namespace {

constexpr double kMmPerM = 1000.0;

/// urdfdom reports through console_bridge (stderr, several lines): collect its errors instead,
/// so a broken file becomes one message.
class CapturingHandler final : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty())
            first = text;
    }
    std::string first;
};

RigidTransform toTransform(const urdf::Pose& pose) {
    RigidTransform t;
    const urdf::Rotation& r = pose.rotation;
    t.rotation = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    t.translation = Vec3(pose.position.x, pose.position.y, pose.position.z) * kMmPerM;
    return t;
}

[[noreturn]] void fail(const std::string& source, const std::string& why) {
    throw InputError(source + ": " + why);
}

void addShapes(RobotModel& model, const urdf::Link& link, int frame,
               const RigidTransform& inFrame) {
    auto add = [&](const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                   bool collision) {
        if (!geometry)
            return;
        LinkShape shape;
        shape.link = link.name;
        shape.frame = frame;
        shape.collision = collision;
        shape.origin = inFrame * toTransform(origin);
        switch (geometry->type) {
        case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(*geometry);
            shape.type = LinkShape::Type::Box;
            shape.size = Vec3(box.dim.x, box.dim.y, box.dim.z) * kMmPerM;
            break;
        }
        case urdf::Geometry::CYLINDER: {
            const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
            shape.type = LinkShape::Type::Cylinder;
            shape.radius = cylinder.radius * kMmPerM;
            shape.length = cylinder.length * kMmPerM;
            break;
        }
        case urdf::Geometry::SPHERE:
            shape.type = LinkShape::Type::Sphere;
            shape.radius = static_cast<const urdf::Sphere&>(*geometry).radius * kMmPerM;
            break;
        case urdf::Geometry::MESH: {
            const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
            shape.type = LinkShape::Type::Mesh;
            shape.meshFile = mesh.filename;
            shape.meshPath = resolveMeshFile(mesh.filename, model.source);
            shape.size = Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
            break;
        }
        default:
            return;
        }
        model.shapes.push_back(std::move(shape));
    };
    for (const auto& v : link.visual_array)
        if (v)
            add(v->geometry, v->origin, false);
    for (const auto& c : link.collision_array)
        if (c)
            add(c->geometry, c->origin, true);
}

urdf::ModelInterfaceSharedPtr parseQuietly(const std::string& xml, std::string& error) {
    // console_bridge's handler is process-global: one parse at a time.
    static std::mutex mutex;
    const std::lock_guard lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf::ModelInterfaceSharedPtr model;
    try {
        model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
        handler.first = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    error = handler.first;
    return model;
}

} // namespace

std::string resolveMeshFile(const std::string& meshFile, const std::string& urdfPath) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(urdfPath).parent_path();
    const std::string_view package = "package://", file = "file://";
    std::string_view name = meshFile;
    if (name.substr(0, file.size()) == file)
        return std::string(name.substr(file.size()));
    if (name.substr(0, package.size()) == package) {
        name.remove_prefix(package.size());
        const auto slash = name.find('/');
        const fs::path rest(std::string(slash == name.npos ? name : name.substr(slash + 1)));
        for (const fs::path& candidate : {folder / rest, folder.parent_path() / rest})
            if (std::error_code ec; fs::exists(candidate, ec))
                return candidate.string();
        return (folder / rest).string();
    }
    const fs::path path(meshFile);
    return path.is_absolute() ? meshFile : (folder / path).string();
}

RobotModel parseRobotModel(const std::string& xml, const std::string& source) {
    std::string parseError;
    const urdf::ModelInterfaceSharedPtr urdfModel = parseQuietly(xml, parseError);
    if (!urdfModel)
        fail(source, "not a valid URDF" + (parseError.empty() ? std::string() : ": " + parseError));
    if (!urdfModel->getLink("base_link"))
        fail(source, "no link 'base_link'");
    urdf::LinkConstSharedPtr tip = urdfModel->getLink("tool0");
    if (!tip)
        fail(source, "no link 'tool0'");

    // Walk tool0 → base_link, then lay the chain out base first.
    std::vector<urdf::JointConstSharedPtr> chain;
    std::vector<urdf::LinkConstSharedPtr> links{tip};
    for (urdf::LinkConstSharedPtr link = tip; link->name != "base_link";) {
        if (!link->parent_joint)
            fail(source, "tool0 is not below base_link");
        chain.push_back(link->parent_joint);
        link = link->getParent();
        if (!link)
            fail(source, "tool0 is not below base_link");
        links.push_back(link);
    }
    std::reverse(chain.begin(), chain.end());
    std::reverse(links.begin(), links.end());

    RobotModel model;
    model.name = urdfModel->getName();
    model.source = source;
    RigidTransform pending; // fixed transforms since the last revolute joint
    int revolute = 0;
    addShapes(model, *links[0], -1, RigidTransform{});
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const urdf::Joint& joint = *chain[k];
        pending = pending * toTransform(joint.parent_to_joint_origin_transform);
        if (joint.type == urdf::Joint::FIXED) {
            addShapes(model, *links[k + 1], revolute - 1, pending);
            continue;
        }
        if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS)
            fail(source, "joint '" + joint.name +
                             "' between base_link and tool0 is neither "
                             "revolute nor fixed");
        if (revolute == kJointCount)
            fail(source, "more than six revolute joints between base_link and tool0");
        RobotJoint& out = model.joints[static_cast<std::size_t>(revolute)];
        out.name = joint.name;
        out.origin = pending;
        const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
        if (!(axis.norm() > 1e-9))
            fail(source, "joint '" + joint.name + "' has no axis");
        out.axis = axis.normalized();
        if (joint.type == urdf::Joint::CONTINUOUS || !joint.limits) {
            out.limits.lower = -2.0 * M_PI;
            out.limits.upper = 2.0 * M_PI;
        } else {
            out.limits.lower = joint.limits->lower;
            out.limits.upper = joint.limits->upper;
            out.limits.velocity = joint.limits->velocity;
        }
        if (!std::isfinite(out.limits.lower) || !std::isfinite(out.limits.upper) ||
            !(out.limits.lower < out.limits.upper))
            fail(source, "joint '" + joint.name + "' has no valid position limits");
        pending = RigidTransform{};
        addShapes(model, *links[k + 1], revolute, pending);
        ++revolute;
    }
    if (revolute != kJointCount)
        fail(source, "the chain base_link → tool0 has " + std::to_string(revolute) +
                         " revolute joints, six are needed");
    model.tool0 = pending;
    return model;
}

RobotModel loadRobotModel(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, "cannot read the file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseRobotModel(text.str(), path);
}

} // namespace geocover::robot
