#include "host/program_files.h"

#include "geometry/error.h"

#include <QSaveFile>
#include <memory>

namespace geocover::host {

QStringList writeProgramFiles(const std::vector<pluginapi::PostFile>& files, const QDir& dir) {
    std::vector<std::unique_ptr<QSaveFile>> pending;
    QStringList written;
    const auto fail = [](const QSaveFile& file) {
        throw InputError(
            (file.fileName() + QStringLiteral(": cannot write (") + file.errorString() + QLatin1Char(')'))
                .toStdString());
    };
    for (const pluginapi::PostFile& f : files) {
        auto file = std::make_unique<QSaveFile>(dir.filePath(f.name));
        if (!file->open(QIODevice::WriteOnly) || file->write(f.content) != f.content.size())
            fail(*file);
        written << file->fileName();
        pending.push_back(std::move(file));
    }
    for (const auto& file : pending)
        if (!file->commit())
            fail(*file);
    return written;
}

} // namespace geocover::host
