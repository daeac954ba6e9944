#include "gui/robot_meshes.h"

#include "io/stl_reader.h"
#include "robot/robot_model.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

namespace geocover::gui {

namespace {

struct CachedMesh {
    QDateTime modified;
    std::shared_ptr<const geometry::TriangleMesh> mesh;
    QString problem;
};

} // namespace

std::shared_ptr<const geometry::TriangleMesh> linkMesh(const robot::LinkShape& shape,
                                                       QString* problem) {
    static std::mutex mutex;
    static std::map<std::string, CachedMesh> cache;
    const QString path = QString::fromStdString(shape.meshPath);
    const QFileInfo info(path);
    const std::lock_guard lock(mutex);
    CachedMesh& entry = cache[shape.meshPath];
    if (entry.modified != info.lastModified() || (!entry.mesh && entry.problem.isEmpty())) {
        entry = {info.lastModified(), nullptr, {}};
        const QString link = QString::fromStdString(shape.link);
        const QString given = QString::fromStdString(shape.meshFile);
        if (!info.exists()) {
            entry.problem = QCoreApplication::translate(
                                "RobotMeshes", "link %1: mesh '%2' not found (looked for %3)")
                                .arg(link, given, path);
        } else if (info.suffix().compare(QLatin1String("stl"), Qt::CaseInsensitive) != 0) {
            entry.problem = QCoreApplication::translate(
                                "RobotMeshes", "link %1: mesh '%2': only STL meshes are drawn")
                                .arg(link, given);
        } else {
            try {
                entry.mesh = std::make_shared<const geometry::TriangleMesh>(
                    io::readStl(std::filesystem::path(shape.meshPath)));
            } catch (const std::exception& e) {
                entry.problem = QCoreApplication::translate("RobotMeshes", "link %1: %2")
                                    .arg(link, QString::fromUtf8(e.what()));
            }
        }
    }
    if (problem)
        *problem = entry.problem;
    return entry.mesh;
}

QStringList meshProblems(const robot::RobotModel& model) {
    QStringList out;
    const bool anyVisual = std::any_of(model.shapes.begin(), model.shapes.end(),
                                       [](const robot::LinkShape& s) { return !s.collision; });
    for (const robot::LinkShape& s : model.shapes) {
        if (s.type != robot::LinkShape::Type::Mesh || s.collision == anyVisual)
            continue;
        QString problem;
        if (!linkMesh(s, &problem))
            out << QCoreApplication::translate("RobotMeshes", "Robot %1: %2")
                       .arg(QString::fromStdString(model.name), problem);
    }
    return out;
}

} // namespace geocover::gui
