// Autosave to a recovery file, and finding and loading recovery files after a crash.
#include "document/document.h"
#include "geometry/error.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QThreadPool>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>

namespace geocover::document {
namespace {

const QString kSuffix = QStringLiteral(".autosave");

QJsonObject autosaveMarker(const QString& projectPath) {
    return QJsonObject{{"autosave", QJsonObject{{"project", projectPath}}}};
}

void writeAutosave(const ProjectData& data, const QString& path, const QString& projectPath) {
    const QString dir = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(dir))
        throw InputError((dir + ": cannot create the recovery folder").toStdString());
    writeProjectFile(data, path, autosaveMarker(projectPath));
}

} // namespace

void Document::setAutosaveInterval(int ms) {
    if (ms <= 0)
        m_autosaveTimer->stop();
    else
        m_autosaveTimer->start(ms);
}

int Document::autosaveInterval() const {
    return m_autosaveTimer->isActive() ? m_autosaveTimer->interval() : 0;
}

QString Document::recoveryFileFor(const QString& projectPath) {
    return projectPath + kSuffix;
}

QString Document::untitledRecoveryDir() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/recovery");
}

QString Document::recoveryFilePath() const {
    return m_filePath.isEmpty() ? m_untitledRecoveryPath : recoveryFileFor(m_filePath);
}

void Document::autosaveNow() {
    m_savePool->waitForDone();
    writeAutosave(withCurrentSession(), recoveryFilePath(), m_filePath);
    m_autosavedRevision = m_revision;
    emit autosaved(recoveryFilePath());
}

void Document::autosaveTick() {
    if (!isModified() || m_revision == m_autosavedRevision || m_savePool->activeThreadCount() > 0)
        return;
    // The snapshot shares the mesh and the set nodes (immutable); the copy is cheap and the
    // writing happens off this thread.
    const ProjectData snapshot = withCurrentSession();
    const QString path = recoveryFilePath();
    const QString project = m_filePath;
    const quint64 revision = m_revision;
    m_savePool->start([this, snapshot, path, project, revision] {
        QString error;
        try {
            writeAutosave(snapshot, path, project);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            this,
            [this, path, revision, error] {
                if (!error.isEmpty()) {
                    emit autosaveFailed(error);
                    return;
                }
                m_autosavedRevision = std::max(m_autosavedRevision, revision);
                emit autosaved(path);
            },
            Qt::QueuedConnection);
    });
}

void Document::discardRecoveryFile() {
    m_savePool->waitForDone();
    QFile::remove(recoveryFilePath());
}

void Document::recover(const QString& autosavePath) {
    QString project;
    ProjectData data = readProjectFile(autosavePath, m_criteria, &project);
    replaceAll(std::move(data), project);
    if (project.isEmpty())
        m_untitledRecoveryPath = QFileInfo(autosavePath).absoluteFilePath();
    m_undo->resetClean(); // recovered work is not saved until the user saves it
}

std::vector<RecoveryFile> Document::findRecoveryFiles(const QString& projectPath) {
    std::vector<RecoveryFile> found;
    if (!projectPath.isEmpty()) {
        const QFileInfo autosave(recoveryFileFor(projectPath));
        const QFileInfo project(projectPath);
        if (autosave.isFile() &&
            (!project.exists() || autosave.lastModified() >= project.lastModified()))
            found.push_back(
                {autosave.absoluteFilePath(), project.absoluteFilePath(), autosave.lastModified()});
        return found;
    }
    const QDir dir(untitledRecoveryDir());
    const QFileInfoList files =
        dir.entryInfoList({QStringLiteral("untitled-*.cppproj.autosave")}, QDir::Files);
    for (const QFileInfo& f : files)
        found.push_back({f.absoluteFilePath(), QString(), f.lastModified()});
    std::sort(found.begin(), found.end(),
              [](const RecoveryFile& a, const RecoveryFile& b) { return a.modified > b.modified; });
    return found;
}

} // namespace geocover::document
