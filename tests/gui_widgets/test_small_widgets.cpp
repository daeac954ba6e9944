// The message log (counts, lines, Clear, the Qt message handler from other threads), the
// preferences (QSettings round trip, bad entries), the shortcuts dialog and the plugins dialog.

#include "host/plugin_manager.h"
#include "widgets/about_plugins_dialog.h"
#include "widgets/message_log.h"
#include "widgets/preferences.h"
#include "widgets/preferences_dialog.h"
#include "widgets/shortcuts_dialog.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTreeWidget>

using namespace geocover;
using gui::MessageLog;
using Level = MessageLog::Level;

namespace {

QtMessageHandler g_before = nullptr;
int g_chained = 0;

/// Stands in for whatever handler the program had: counts what reaches it.
void countingHandler(QtMsgType, const QMessageLogContext&, const QString&) {
    ++g_chained;
}

} // namespace

class TestSmallWidgets : public QObject {
    Q_OBJECT

private slots:
    void logCountsAndLines() {
        MessageLog log;
        QSignalSpy appended(&log, &MessageLog::appended);
        log.append(Level::Info, QStringLiteral("panel loaded"));
        log.append(Level::Warning, QStringLiteral("12 degenerate triangles removed"));
        log.append(Level::Error, QStringLiteral("plate.stl: not an STL file"));
        log.append(Level::Warning, QStringLiteral("second warning"));
        QCOMPARE(appended.count(), 4);
        QCOMPARE(log.count(Level::Info), 1);
        QCOMPARE(log.count(Level::Warning), 2);
        QCOMPARE(log.count(Level::Error), 1);
        const QStringList lines = log.lines();
        QCOMPARE(lines.size(), 4);
        QVERIFY(lines[0].endsWith(QLatin1String(" info panel loaded")));
        QVERIFY(lines[2].endsWith(QLatin1String(" error plate.stl: not an STL file")));
        QCOMPARE(lines[1].indexOf(QLatin1Char(':')), 2); // starts with hh:mm:ss

        auto* clear = log.findChild<QPushButton*>(QStringLiteral("clearLog"));
        QVERIFY(clear);
        clear->click();
        QCOMPARE(log.lines().size(), 0);
        QCOMPARE(log.count(Level::Warning), 0);
    }

    void logDropsTheOldestBeyondItsLimit() {
        MessageLog log;
        for (int i = 0; i < MessageLog::kMaxLines + 10; ++i)
            log.append(i < 10 ? Level::Error : Level::Info, QString::number(i));
        QCOMPARE(log.lines().size(), MessageLog::kMaxLines);
        QCOMPARE(log.count(Level::Error), 0); // the ten oldest were the errors
        QVERIFY(log.lines().front().endsWith(QLatin1String(" info 10")));
    }

    void qtMessagesReachTheLogAndTheOldHandler() {
        g_before = qInstallMessageHandler(countingHandler);
        g_chained = 0;
        {
            MessageLog log;
            log.installQtMessageHandler();
            qWarning("warning from the main thread");
            QThread* worker = QThread::create([] { qCritical("critical from a worker"); });
            worker->start();
            QVERIFY(worker->wait(10000));
            delete worker;
            qDebug("debug is not logged");
            QCOMPARE(log.lines().size(), 0); // queued: arrives through the event loop
            QTRY_COMPARE(log.lines().size(), 2);
            QCOMPARE(log.count(Level::Warning), 1);
            QCOMPARE(log.count(Level::Error), 1);
            QVERIFY(log.lines()
                        .join(QLatin1Char('\n'))
                        .contains(QLatin1String("critical from a worker")));
            QCOMPARE(g_chained, 3); // every message still reaches the previous handler
        }
        // The log is gone: its handler is uninstalled and the previous one is back.
        QVERIFY(qInstallMessageHandler(g_before) == &countingHandler);
    }

    void preferencesRoundTrip() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath(QStringLiteral("geocover.ini"));
        gui::Preferences p;
        p.language = QStringLiteral("fr");
        p.autosaveMinutes = 0;
        p.autoPreview = false;
        p.previewLineLengthMm = 350.5;
        {
            QSettings settings(file, QSettings::IniFormat);
            p.save(settings);
        }
        {
            QSettings settings(file, QSettings::IniFormat);
            QCOMPARE(settings.value(QStringLiteral("preferences/language")).toString(),
                     QStringLiteral("fr"));
            const gui::Preferences loaded = gui::Preferences::load(settings);
            QCOMPARE(loaded.language, p.language);
            QCOMPARE(loaded.autosaveMinutes, 0);
            QCOMPARE(loaded.autoPreview, false);
            QCOMPARE(loaded.previewLineLengthMm, 350.5);
            QVERIFY(loaded == p);
        }
        // Empty settings give the defaults; hand-broken entries fall back to them one by one.
        QSettings empty(dir.filePath(QStringLiteral("empty.ini")), QSettings::IniFormat);
        QVERIFY(gui::Preferences::load(empty) == gui::Preferences{});
        QFile broken(dir.filePath(QStringLiteral("broken.ini")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("[preferences]\nlanguage=klingon\nautosaveMinutes=-3\nautoPreview=maybe\n"
                     "previewLineLengthMm=abc\n");
        broken.close();
        QSettings bad(broken.fileName(), QSettings::IniFormat);
        QVERIFY(gui::Preferences::load(bad) == gui::Preferences{});
    }

    void preferencesDialogShowsAndReturns() {
        gui::PreferencesDialog dialog;
        QVERIFY(dialog.preferences() == gui::Preferences{});
        gui::Preferences p;
        p.language = QStringLiteral("de");
        p.autosaveMinutes = 15;
        p.autoPreview = false;
        p.previewLineLengthMm = 500;
        dialog.setPreferences(p);
        QVERIFY(dialog.preferences() == p);
        auto* language = dialog.findChild<QComboBox*>(QStringLiteral("language"));
        QVERIFY(language);
        QCOMPARE(language->currentText(), QStringLiteral("Deutsch"));
        QStringList names;
        for (int i = 0; i < language->count(); ++i)
            names << language->itemText(i);
        QVERIFY(names.contains(QStringLiteral("English")));
        QVERIFY(names.contains(QStringLiteral("Français")));
        language->setCurrentIndex(0);
        QCOMPARE(dialog.preferences().language, QString()); // system default
    }

    void shortcutsDialogListsActionsByMenu() {
        QAction open(QStringLiteral("&Open…"));
        open.setShortcut(QKeySequence::Open);
        open.setToolTip(QStringLiteral("Open a project or a panel"));
        QAction save(QStringLiteral("Save && &Close"));
        save.setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_W), QKeySequence(Qt::Key_F10)});
        QAction separator;
        separator.setSeparator(true);
        QAction undo(QStringLiteral("&Undo"));
        undo.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
        gui::ShortcutsDialog dialog({{QStringLiteral("&File"), {&open, &separator, &save}},
                                     {QStringLiteral("&Edit"), {&undo}}});
        QTreeWidget* tree = dialog.tree();
        QCOMPARE(tree->topLevelItemCount(), 2);
        QTreeWidgetItem* file = tree->topLevelItem(0);
        QCOMPARE(file->text(0), QStringLiteral("File"));
        QCOMPARE(file->childCount(), 2); // the separator is left out
        QCOMPARE(file->child(0)->text(0), QStringLiteral("Open…"));
        QCOMPARE(file->child(0)->text(1),
                 QKeySequence(QKeySequence::Open).toString(QKeySequence::NativeText));
        QCOMPARE(file->child(0)->text(2), QStringLiteral("Open a project or a panel"));
        QCOMPARE(file->child(1)->text(0), QStringLiteral("Save & Close"));
        QCOMPARE(file->child(1)->text(1),
                 QKeySequence(Qt::CTRL | Qt::Key_W).toString(QKeySequence::NativeText) +
                     QStringLiteral(", F10"));
        QCOMPARE(file->child(1)->text(2), QString()); // no tooltip beyond the text

        dialog.setFilter(QStringLiteral("undo"));
        QVERIFY(file->isHidden());
        QVERIFY(!tree->topLevelItem(1)->isHidden());
        dialog.setFilter(QString());
        QVERIFY(!file->isHidden() && !file->child(1)->isHidden());
        QCOMPARE(gui::ShortcutsDialog::withoutMnemonic(QStringLiteral("&&A&b")),
                 QStringLiteral("&Ab"));
    }

    void pluginsDialogMarksWhatDidNotLoad() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile junk(dir.filePath(QStringLiteral("libgeocover_junk.so")));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("not a shared library");
        junk.close();
        host::PluginManager plugins(
            {QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins"), dir.path()});
        plugins.discover();
        const auto& records = plugins.plugins();
        QVERIFY(records.size() >= 3);

        gui::AboutPluginsDialog dialog(plugins);
        QTableWidget* table = dialog.table();
        QCOMPARE(table->rowCount(), int(records.size()));
        bool sawLoaded = false;
        bool sawJunk = false;
        for (int row = 0; row < table->rowCount(); ++row) {
            const host::PluginRecord& record = records[std::size_t(row)];
            using C = gui::AboutPluginsDialog;
            QCOMPARE(table->item(row, C::IdColumn)->text(), record.meta.id);
            QCOMPARE(table->item(row, C::StateColumn)->text(),
                     host::pluginStateName(record.state));
            QCOMPARE(table->item(row, C::ErrorColumn)->text(), record.error);
            QCOMPARE(QDir::fromNativeSeparators(table->item(row, C::FileColumn)->text()),
                     record.file);
            const bool marked = !table->item(row, C::StateColumn)->icon().isNull();
            QCOMPARE(marked, record.state != host::PluginRecord::State::Loaded);
            if (record.state == host::PluginRecord::State::Loaded) {
                sawLoaded = true;
                QVERIFY(!table->item(row, C::KindColumn)->text().isEmpty());
                QVERIFY(!table->item(row, C::VersionColumn)->text().isEmpty());
            }
            if (record.file.endsWith(QLatin1String("libgeocover_junk.so"))) {
                sawJunk = true;
                QVERIFY(!record.error.isEmpty());
            }
        }
        QVERIFY(sawLoaded);
        QVERIFY(sawJunk);
    }
};

QTEST_MAIN(TestSmallWidgets)
#include "test_small_widgets.moc"
