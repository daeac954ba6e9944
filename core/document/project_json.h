#pragma once

#include "document/project_data.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace geocover::document {

class CriterionProvider;

/// The .cppproj format version this build writes. A file with a newer major version is refused;
/// a newer minor version is read, and its unknown fields are kept and written back.
/// 1.1 added the panel's "zone" (the engineer's inspection zone); 1.0 files still open (their
/// zone is the default). 1.2 added the optional "cell" (the robot cell); older files have none.
inline constexpr int kProjectFormatMajor = 1;
inline constexpr int kProjectFormatMinor = 2;

struct ProjectJsonOptions {
    /// false: the mesh's counts and SHA-256 instead of its data (for comparing documents).
    bool embedMesh = true;
};

/// The project as JSON (docs/file-formats.md): {"format": "geocover-project", "version": {major,
/// minor}, panel, camera, planning, sessions, sets, travel, export}. Deterministic: equal data
/// gives byte-identical output.
QJsonObject projectToJson(const ProjectData& data, const ProjectJsonOptions& options = {});

/// Reads projectToJson's output and validates all of it: mesh sizes against counts, index range,
/// finite numbers, unit vectors, ids, start points on the mesh, and (when `criteria` is given)
/// known criterion ids and valid parameters. Builds the PanelMesh. Throws InputError
/// "<source>: <field path>: <reason>". `autosaveOf`, if given, receives the project path an
/// autosave file was written for (empty for a normal file or an untitled document).
ProjectData projectFromJson(const QJsonObject& json, const QString& source,
                            const CriterionProvider* criteria, QString* autosaveOf = nullptr);

/// Parses bytes (JSON text) as a project; throws InputError naming `source`.
ProjectData projectFromBytes(const QByteArray& bytes, const QString& source,
                             const CriterionProvider* criteria, QString* autosaveOf = nullptr);

/// Reads a .cppproj file. Thread-safe (no Qt objects touched), so it can run in the background.
ProjectData readProjectFile(const QString& path, const CriterionProvider* criteria,
                            QString* autosaveOf = nullptr);

/// The bytes writeProjectFile writes (indented JSON).
QByteArray projectToBytes(const ProjectData& data, const QJsonObject& rootExtras = {});

/// Writes atomically through QSaveFile: the previous file stays intact if anything fails or the
/// process dies. `rootExtras` are added at the top level (the autosave marker). Throws InputError.
void writeProjectFile(const ProjectData& data, const QString& path,
                      const QJsonObject& rootExtras = {});

} // namespace geocover::document
