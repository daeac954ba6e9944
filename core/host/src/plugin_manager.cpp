#include "host/plugin_manager.h"

#include "geometry/error.h"
#include "host/metadata_check.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>
#include <QSet>

namespace geocover::host {

namespace {

using State = PluginRecord::State;

// Qt's messages name the file up to three times ("Failed to extract plugin meta data from 'f':
// 'f' is not a valid ELF object (...)", "Cannot load library f: (f: undefined symbol: x)"); the
// record has the file already, so keep only what Qt says after its last mention. Qt names the
// file as the loader resolved it (canonical path), hence loader.fileName().
QString afterLastMention(const QPluginLoader& loader) {
    QString reason = loader.errorString();
    const QString file = loader.fileName();
    for (const QString& mention :
         {QLatin1Char('\'') + file + QStringLiteral("' "), file + QStringLiteral(": ")}) {
        const qsizetype at = reason.lastIndexOf(mention);
        if (at >= 0) {
            reason = reason.mid(at + mention.size());
            break;
        }
    }
    if (reason.startsWith(QLatin1String("is ")))
        reason = reason.mid(3);
    if (reason.endsWith(QLatin1Char(')')) && !reason.contains(QLatin1Char('(')))
        reason.chop(1);
    return reason.trimmed();
}

QString notAPluginReason(const QPluginLoader& loader) {
    const QString reason = afterLastMention(loader);
    if (reason.isEmpty() || reason == QLatin1String("Unknown error"))
        return QStringLiteral("not a Qt plugin (no plugin metadata found)");
    return reason;
}

QStringList libraryFiles(const QDir& dir) {
    QStringList files;
    const QFileInfoList entries = dir.entryInfoList(QDir::Files, QDir::Name);
    for (const QFileInfo& entry : entries)
        if (QLibrary::isLibrary(entry.fileName()))
            files << entry.absoluteFilePath();
    return files;
}

} // namespace

QString pluginStateName(PluginRecord::State state) {
    switch (state) {
    case State::Loaded:
        return QStringLiteral("loaded");
    case State::Invalid:
        return QStringLiteral("invalid");
    case State::Failed:
        return QStringLiteral("failed");
    case State::Duplicate:
        return QStringLiteral("duplicate");
    }
    return {};
}

PluginManager::PluginManager(QStringList searchPaths)
    : m_searchPaths(std::move(searchPaths)) {}

QStringList PluginManager::defaultSearchPaths() {
    QStringList paths;
    const QString env = QString::fromLocal8Bit(qgetenv("GEOCOVER_PLUGIN_PATH"));
    for (const QString& entry : env.split(QDir::listSeparator(), Qt::SkipEmptyParts))
        paths << QDir::cleanPath(QFileInfo(entry).absoluteFilePath());
    // applicationDirPath() needs an application object; library users without one (a fuzzer,
    // a tool) still get the environment and install paths.
    if (QCoreApplication::instance())
        paths << QDir::cleanPath(QCoreApplication::applicationDirPath() +
                                 QStringLiteral("/../lib/geocover/plugins"));
    paths << QDir::cleanPath(QStringLiteral(GEOCOVER_INSTALLED_PLUGIN_DIR));
    paths.removeDuplicates();
    return paths;
}

void PluginManager::discover() {
    m_plugins.clear();
    // The same directory or file can be reached twice (the build tree is the install prefix,
    // a symlink, a path listed twice): report each file once, not as its own duplicate.
    QSet<QString> seenDirs;
    QSet<QString> seenFiles;
    for (const QString& path : m_searchPaths) {
        const QDir dir(path);
        const QString canonicalDir = dir.canonicalPath();
        if (canonicalDir.isEmpty() || seenDirs.contains(canonicalDir))
            continue;
        seenDirs.insert(canonicalDir);
        for (const QString& file : libraryFiles(dir)) {
            const QString canonicalFile = QFileInfo(file).canonicalFilePath();
            if (seenFiles.contains(canonicalFile))
                continue;
            seenFiles.insert(canonicalFile);
            PluginRecord record = inspect(file);
            if (record.state == State::Loaded) {
                const PluginRecord* first = find(record.meta.id);
                if (first && first->state == State::Loaded) {
                    record.state = State::Duplicate;
                    record.error = QStringLiteral("id '%1' is already provided by %2")
                                       .arg(record.meta.id, first->file);
                } else {
                    load(record);
                }
            }
            m_plugins.push_back(std::move(record));
        }
    }
}

// Reads and checks the metadata only; nothing of the plugin's code runs here. A record that
// comes back Loaded is a candidate that load() still has to confirm.
PluginRecord PluginManager::inspect(const QString& file) const {
    PluginRecord record;
    record.file = file;
    // Qt warns on stderr about files it cannot map; an empty file is simply not a plugin.
    if (QFileInfo(file).size() == 0) {
        record.state = State::Invalid;
        record.error = QStringLiteral("not a Qt plugin (the file is empty)");
        return record;
    }
    const QPluginLoader loader(file);
    const QJsonObject raw = loader.metaData();
    if (raw.isEmpty()) {
        record.state = State::Invalid;
        record.error = notAPluginReason(loader);
        return record;
    }
    try {
        record.meta = parsePluginMetadata(raw);
        record.state = State::Loaded;
    } catch (const InputError& e) {
        record.meta = readPluginMetadataUnchecked(raw);
        record.state = State::Invalid;
        record.error = QString::fromStdString(e.what());
    }
    return record;
}

void PluginManager::load(PluginRecord& record) const {
    QPluginLoader loader(record.file);
    // Resolve every symbol now: a missing one then fails here, with a message, instead of
    // killing the program later at the first call that needs it.
    loader.setLoadHints(QLibrary::ResolveAllSymbolsHint);
    QObject* object = loader.instance();
    if (!object) {
        record.state = State::Failed;
        record.error = QStringLiteral("cannot be loaded: ") + afterLastMention(loader);
        return;
    }
    // qobject_cast to the interface is exactly this test; doing it by IID covers every kind,
    // including those whose interface this build does not declare yet.
    const QByteArray iid = record.meta.iid.toLatin1();
    if (!object->qt_metacast(iid.constData())) {
        record.state = State::Failed;
        record.error =
            QStringLiteral("its root object %1 does not implement %2, which its "
                           "metadata promises")
                .arg(QString::fromLatin1(object->metaObject()->className()), record.meta.iid);
        loader.unload();
        return;
    }
    record.state = State::Loaded;
    record.error.clear();
    record.instance = object;
}

pluginapi::ImporterPlugin* PluginManager::importerForExtension(QStringView extension) const {
    if (extension.startsWith(QLatin1Char('.')))
        extension = extension.mid(1);
    for (const auto& [record, importer] : instancesOf<pluginapi::ImporterPlugin>()) {
        for (const QString& claimed : importer->fileExtensions())
            if (claimed.compare(extension, Qt::CaseInsensitive) == 0)
                return importer;
    }
    return nullptr;
}

const PluginRecord* PluginManager::find(QStringView id) const {
    const PluginRecord* first = nullptr;
    for (const PluginRecord& record : m_plugins) {
        if (record.meta.id != id)
            continue;
        if (record.state == State::Loaded)
            return &record;
        if (!first)
            first = &record;
    }
    return first;
}

} // namespace geocover::host
