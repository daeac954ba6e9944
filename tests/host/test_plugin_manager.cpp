// PluginManager on a directory of good, broken and bogus plugin files: the good ones load, every
// other file is refused with its reason, and nothing takes the test process down.
#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "pluginapi/importer_plugin.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;
using namespace geocover::host;
using namespace geocover::pluginapi;
using State = PluginRecord::State;

namespace {

const QString kRealPluginDir =
    QDir::cleanPath(QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins"));
const QString kFixtureDir = QStringLiteral(GEOCOVER_FIXTURE_PLUGIN_DIR);

bool writeFile(const QString& path, const QByteArray& content) {
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(content) == content.size();
}

// A copy of a real plugin claiming another CPU (e_machine = AArch64 at offset 18 of the ELF
// header): a "wrong architecture" library without needing a cross compiler.
bool writeWrongArchCopy(const QString& from, const QString& to) {
    QFile in(from);
    if (!in.open(QIODevice::ReadOnly))
        return false;
    QByteArray elf = in.readAll();
    if (elf.size() < 64 || !elf.startsWith("\x7f"
                                           "ELF"))
        return false;
    elf[18] = char(0xB7);
    elf[19] = char(0x00);
    return writeFile(to, elf);
}

} // namespace

class TestPluginManager : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QStringList m_libraryFiles; // every file in m_dir that should appear as a record

    QString path(const QString& name) const { return m_dir.filePath(name); }

    const PluginRecord& record(const PluginManager& manager, const QString& fileName) {
        for (const PluginRecord& r : manager.plugins())
            if (QFileInfo(r.file).fileName() == fileName)
                return r;
        qFatal("no record for %s", qPrintable(fileName));
    }

    void expectRefused(const PluginManager& manager, const QString& fileName, State state,
                       const QString& reasonStart) {
        const PluginRecord& r = record(manager, fileName);
        QVERIFY2(r.state == state,
                 qPrintable(fileName + QStringLiteral(": ") + pluginStateName(r.state) +
                            QStringLiteral(", ") + r.error));
        QVERIFY2(r.error.startsWith(reasonStart),
                 qPrintable(fileName + QStringLiteral(": ") + r.error));
        QVERIFY(!r.error.contains(QLatin1Char('\n')));
        QCOMPARE(r.instance, nullptr);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const QDir fixtures(kFixtureDir);
        const QStringList built = fixtures.entryList({QStringLiteral("*.so")}, QDir::Files);
        QCOMPARE(built.size(), 10);
        for (const QString& name : built) {
            QVERIFY(QFile::copy(fixtures.filePath(name), path(name)));
            m_libraryFiles << name;
        }
        const QString step = kRealPluginDir + QStringLiteral("/libgeocover_importer_step.so");
        QVERIFY2(QFile::exists(step), qPrintable(step));
        QVERIFY(QFile::copy(step, path(QStringLiteral("libgeocover_importer_step.so"))));
        QVERIFY(QFile::copy(fixtures.filePath(QStringLiteral("libfixture_good.so")),
                            path(QStringLiteral("libzz_duplicate.so"))));
        QVERIFY(writeWrongArchCopy(fixtures.filePath(QStringLiteral("libfixture_good.so")),
                                   path(QStringLiteral("libwrong_arch.so"))));
        QVERIFY(writeFile(path(QStringLiteral("libjunk.so")),
                          "This is a text file that only looks like a library by its name.\n"));
        QVERIFY(writeFile(path(QStringLiteral("libempty.so")), QByteArray()));
        m_libraryFiles << QStringLiteral("libgeocover_importer_step.so")
                       << QStringLiteral("libzz_duplicate.so") << QStringLiteral("libwrong_arch.so")
                       << QStringLiteral("libjunk.so") << QStringLiteral("libempty.so");
        // Not libraries by name, and a subdirectory: never looked at.
        QVERIFY(writeFile(path(QStringLiteral("notes.txt")), "not a plugin\n"));
        QVERIFY(QDir(m_dir.path()).mkdir(QStringLiteral("nested")));
        QVERIFY(QFile::copy(fixtures.filePath(QStringLiteral("libfixture_good.so")),
                            path(QStringLiteral("nested/libnested.so"))));
    }

    void everyLibraryFileGetsOneRecord() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        QStringList seen;
        for (const PluginRecord& r : manager.plugins()) {
            // The log shows every reason as a user would read it.
            qInfo("%s: %s %s", qPrintable(QFileInfo(r.file).fileName()),
                  qPrintable(pluginStateName(r.state)), qPrintable(r.error));
            seen << QFileInfo(r.file).fileName();
            QVERIFY(QFileInfo(r.file).isAbsolute());
            QCOMPARE(r.state == State::Loaded, r.error.isEmpty());
            QCOMPARE(r.state == State::Loaded, r.instance != nullptr);
        }
        QStringList expected = m_libraryFiles;
        expected.sort();
        QCOMPARE(seen, expected); // by name, notes.txt and nested/ not included
    }

    void goodPluginsLoad() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        const PluginRecord& good = record(manager, QStringLiteral("libfixture_good.so"));
        QCOMPARE(good.state, State::Loaded);
        QCOMPARE(good.meta.id, QStringLiteral("fixture-good"));
        QCOMPARE(good.meta.kind, QStringLiteral("importer"));
        QCOMPARE(good.meta.version, QStringLiteral("1.0.0"));
        QCOMPARE(good.meta.apiVersion, kPluginApiVersion);
        QVERIFY(qobject_cast<ImporterPlugin*>(good.instance));

        const PluginRecord& step = record(manager, QStringLiteral("libgeocover_importer_step.so"));
        QCOMPARE(step.state, State::Loaded);
        QCOMPARE(step.meta.id, QStringLiteral("step"));
        QCOMPARE(step.meta.kind, QStringLiteral("importer"));

        const auto importers = manager.instancesOf<ImporterPlugin>();
        QCOMPARE(importers.size(), std::size_t(2));
        QCOMPARE(importers[0].first->meta.id, QStringLiteral("fixture-good"));
        QCOMPARE(importers[1].first->meta.id, QStringLiteral("step"));
    }

    void brokenMetadataIsRefusedBeforeLoading() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        const QString api = QString::number(kPluginApiVersion);
        const QString next = QString::number(kPluginApiVersion + 1);
        expectRefused(
            manager, QStringLiteral("libfixture_api_next.so"), State::Invalid,
            QStringLiteral("built for plugin API %1, this GeoCover speaks %2").arg(next, api));
        expectRefused(manager, QStringLiteral("libfixture_upper_id.so"), State::Invalid,
                      QStringLiteral("Id 'Fixture-Upper' must be lowercase"));
        expectRefused(manager, QStringLiteral("libfixture_kind_mismatch.so"), State::Invalid,
                      QStringLiteral("Kind 'criterion' does not match interface "
                                     "org.geocover.Importer/1"));
        expectRefused(manager, QStringLiteral("libfixture_no_api.so"), State::Invalid,
                      QStringLiteral("metadata has no ApiVersion"));
        expectRefused(manager, QStringLiteral("libfixture_bad_version.so"), State::Invalid,
                      QStringLiteral("Version '1.0' is not of the form x.y.z"));
        expectRefused(manager, QStringLiteral("libfixture_foreign_iid.so"), State::Invalid,
                      QStringLiteral("unknown interface 'org.example.Brush/1'"));
        // Refused plugins are still listed with what they say about themselves.
        QCOMPARE(record(manager, QStringLiteral("libfixture_api_next.so")).meta.id,
                 QStringLiteral("fixture-api-next"));
        QCOMPARE(record(manager, QStringLiteral("libfixture_api_next.so")).meta.apiVersion,
                 kPluginApiVersion + 1);
    }

    void filesThatAreNoPluginsAreRefused() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        expectRefused(manager, QStringLiteral("libempty.so"), State::Invalid,
                      QStringLiteral("not a Qt plugin (the file is empty)"));
        expectRefused(manager, QStringLiteral("libfixture_not_qt.so"), State::Invalid,
                      QStringLiteral("not a Qt plugin (metadata not found)"));
        expectRefused(manager, QStringLiteral("libjunk.so"), State::Invalid,
                      QStringLiteral("not a valid ELF object"));
        const PluginRecord& arch = record(manager, QStringLiteral("libwrong_arch.so"));
        QVERIFY2(arch.state == State::Invalid || arch.state == State::Failed,
                 qPrintable(pluginStateName(arch.state)));
        QVERIFY(!arch.error.isEmpty());
        QVERIFY2(!arch.error.contains(m_dir.path()), qPrintable(arch.error)); // no path noise
        QCOMPARE(arch.instance, nullptr);
    }

    void pluginsThatDoNotLoadFail() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        expectRefused(manager, QStringLiteral("libfixture_no_interface.so"), State::Failed,
                      QStringLiteral("its root object fixture::LyingPlugin does not implement "
                                     "org.geocover.Importer/1"));
        const PluginRecord& unresolved =
            record(manager, QStringLiteral("libfixture_unresolved.so"));
        QCOMPARE(unresolved.state, State::Failed);
        QCOMPARE(unresolved.error, QStringLiteral("cannot be loaded: undefined symbol: "
                                                  "geocover_fixture_symbol_nobody_defines"));
        QCOMPARE(unresolved.meta.id, QStringLiteral("fixture-unresolved"));
    }

    void duplicateIdLosesToTheFirst() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        const PluginRecord& dup = record(manager, QStringLiteral("libzz_duplicate.so"));
        QCOMPARE(dup.state, State::Duplicate);
        QCOMPARE(dup.meta.id, QStringLiteral("fixture-good"));
        QCOMPARE(dup.error, QStringLiteral("id 'fixture-good' is already provided by ") +
                                path(QStringLiteral("libfixture_good.so")));
        QCOMPARE(dup.instance, nullptr);
        QCOMPARE(manager.find(u"fixture-good")->file, path(QStringLiteral("libfixture_good.so")));
    }

    void duplicateAcrossDirectoriesFollowsSearchOrder() {
        PluginManager manager({m_dir.path(), kRealPluginDir});
        manager.discover();
        const PluginRecord* real = nullptr;
        for (const PluginRecord& r : manager.plugins())
            if (QFileInfo(r.file).absolutePath() == QFileInfo(kRealPluginDir).absoluteFilePath() &&
                r.meta.id == QLatin1String("step"))
                real = &r;
        QVERIFY(real);
        QCOMPARE(real->state, State::Duplicate);
        QVERIFY2(real->error.endsWith(path(QStringLiteral("libgeocover_importer_step.so"))),
                 qPrintable(real->error));
        // The real directory holds only real plugins: none of the fixtures leaked into it.
        PluginManager realOnly({kRealPluginDir});
        realOnly.discover();
        for (const PluginRecord& r : realOnly.plugins()) {
            QVERIFY2(!r.meta.id.startsWith(QLatin1String("fixture")), qPrintable(r.file));
            QCOMPARE(r.state, State::Loaded);
        }
    }

    void lookups() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        ImporterPlugin* step = manager.importerForExtension(u"step");
        QVERIFY(step);
        QCOMPARE(manager.importerForExtension(u".STP"), step);
        QCOMPARE(manager.importerForExtension(u"IGES"), step);
        QCOMPARE(manager.importerForExtension(u"igs"), step);
        QVERIFY(manager.importerForExtension(u"fixture"));
        QVERIFY(manager.importerForExtension(u"fixture") != step);
        QCOMPARE(manager.importerForExtension(u"stl"), nullptr);
        QCOMPARE(manager.importerForExtension(u""), nullptr);
        // The unresolved fixture claims ".unresolved" but is not loaded.
        QCOMPARE(manager.importerForExtension(u"unresolved"), nullptr);

        QCOMPARE(manager.find(u"step")->state, State::Loaded);
        QCOMPARE(manager.find(u"fixture-api-next")->state, State::Invalid);
        QCOMPARE(manager.find(u"nothing-here"), nullptr);
    }

    void loadedImporterWorksAcrossTheLibraryBoundary() {
        PluginManager manager({m_dir.path()});
        manager.discover();
        ImporterPlugin* fixture = manager.importerForExtension(u"fixture");
        QVERIFY(fixture);
        const ParameterValues values =
            validateParameters(fixture->parameters(), {{QStringLiteral("scale"), 2.5}},
                               QStringLiteral("fixture-good"));
        const geometry::TriangleMesh mesh =
            fixture->importFile(path(QStringLiteral("notes.txt")), values);
        QCOMPARE(mesh.triangleCount(), std::size_t(1));
        QCOMPARE(mesh.positions[1].x(), 2.5);
        // An InputError thrown inside the plugin arrives as an InputError here.
        bool caught = false;
        try {
            fixture->importFile(path(QStringLiteral("missing.fixture")), values);
        } catch (const InputError& e) {
            caught = QString::fromStdString(e.what()).endsWith(QLatin1String(": no such file"));
        }
        QVERIFY(caught);
    }

    void searchPathsAreEachScannedOnce() {
        PluginManager once({m_dir.path()});
        once.discover();
        PluginManager twice({m_dir.path(), m_dir.path() + QStringLiteral("/."),
                             QStringLiteral("/nonexistent/geocover/plugins")});
        twice.discover();
        QCOMPARE(twice.plugins().size(), once.plugins().size());
        // discover() starts afresh each time.
        twice.discover();
        QCOMPARE(twice.plugins().size(), once.plugins().size());
        for (std::size_t i = 0; i < once.plugins().size(); ++i)
            QCOMPARE(twice.plugins()[i].state, once.plugins()[i].state);

        PluginManager none({QStringLiteral("/nonexistent/geocover/plugins")});
        none.discover();
        QVERIFY(none.plugins().empty());
        QVERIFY(none.instancesOf<ImporterPlugin>().empty());
        QCOMPARE(none.importerForExtension(u"step"), nullptr);
    }

    void symlinkedDirectory() {
        QTemporaryDir other;
        QVERIFY(other.isValid());
        const QString link = other.filePath(QStringLiteral("plugins-link"));
        QVERIFY(QFile::link(m_dir.path(), link));
        PluginManager viaLink({link});
        viaLink.discover();
        PluginManager direct({m_dir.path()});
        direct.discover();
        QCOMPARE(viaLink.plugins().size(), direct.plugins().size());
        for (std::size_t i = 0; i < direct.plugins().size(); ++i) {
            const PluginRecord& r = viaLink.plugins()[i];
            QCOMPARE(r.state, direct.plugins()[i].state);
            // Qt resolves the link in its messages; the reasons stay free of any path.
            if (r.state != State::Duplicate)
                QVERIFY2(!r.error.contains(m_dir.path()) && !r.error.contains(link),
                         qPrintable(r.error));
        }
        // Both names of one directory: scanned once.
        PluginManager both({m_dir.path(), link});
        both.discover();
        QCOMPARE(both.plugins().size(), direct.plugins().size());
    }

    void defaultSearchPaths() {
        qputenv("GEOCOVER_PLUGIN_PATH", "/opt/first::/opt/second/");
        const QStringList paths = PluginManager::defaultSearchPaths();
        qunsetenv("GEOCOVER_PLUGIN_PATH");
        QVERIFY2(paths.size() >= 4, qPrintable(paths.join(QLatin1Char(' '))));
        QCOMPARE(paths[0], QStringLiteral("/opt/first"));
        QCOMPARE(paths[1], QStringLiteral("/opt/second"));
        QCOMPARE(paths[2], QDir::cleanPath(QCoreApplication::applicationDirPath() +
                                           QStringLiteral("/../lib/geocover/plugins")));
        // The test binary sits in <build>/bin: the application-relative path is the build tree's
        // plugin directory.
        QCOMPARE(QFileInfo(paths[2]).canonicalFilePath(),
                 QFileInfo(kRealPluginDir).canonicalFilePath());
        QVERIFY(paths.last().endsWith(QLatin1String("/lib/geocover/plugins")));
        QCOMPARE(PluginManager().searchPaths(), PluginManager::defaultSearchPaths());
    }

    void stateNames() {
        QCOMPARE(pluginStateName(State::Loaded), QStringLiteral("loaded"));
        QCOMPARE(pluginStateName(State::Invalid), QStringLiteral("invalid"));
        QCOMPARE(pluginStateName(State::Failed), QStringLiteral("failed"));
        QCOMPARE(pluginStateName(State::Duplicate), QStringLiteral("duplicate"));
    }
};

QTEST_GUILESS_MAIN(TestPluginManager)
#include "test_plugin_manager.moc"
