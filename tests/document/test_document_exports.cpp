// Exported programs recorded in the project (issue 17): Document::recordExportedPrograms keeps
// each file's SHA-256, post-processor, robot and time, marks the project modified without an
// undo step, replaces an older record of the same path, records nothing when a file cannot be
// read; the records survive a save and a load; a file without them loads with none; a damaged
// record is one message naming the field.

#include "document/document.h"
#include "document/project_json.h"
#include "geometry/error.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace geocover::document;

namespace {

QString write(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

QString sha256(const QByteArray& bytes) {
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

const QDateTime kWhen(QDate(2026, 12, 17), QTime(5, 40, 0), Qt::UTC);

} // namespace

class TestDocumentExports : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void recordsHashPostRobotAndTime() {
        Document d;
        d.save(path("p.cppproj"));
        ExportSettings gcode;
        gcode.postId = QStringLiteral("gcode");
        d.setExportSettings(gcode); // an undoable change after the save
        const int steps = d.undoStack()->count();
        QSignalSpy changed(&d, &Document::exportedProgramsChanged);
        const QString src = write(path("INSPECT.src"), "DEF INSPECT()\nEND\n");
        const QString dat = write(path("INSPECT.dat"), "DEFDAT INSPECT\nENDDAT\n");
        d.recordExportedPrograms({src, dat}, "kuka-krl", "kuka-kr16-2", kWhen);
        QCOMPARE(changed.size(), 1);
        QVERIFY(d.isModified());
        QCOMPARE(d.undoStack()->count(), steps); // not undoable: the files exist regardless
        QCOMPARE(d.exportedPrograms().size(), std::size_t{2});
        const ExportedProgram& p = d.exportedPrograms().front();
        QCOMPARE(p.path, QFileInfo(src).absoluteFilePath());
        QCOMPARE(p.postId, QString("kuka-krl"));
        QCOMPARE(p.robot, QString("kuka-kr16-2"));
        QCOMPARE(p.timeUtc, QString("2026-12-17T05:40:00Z"));
        QCOMPARE(p.sha256, sha256("DEF INSPECT()\nEND\n"));
        // Undo back to the saved state: the records are not saved yet, still modified.
        d.undoStack()->undo();
        QVERIFY(d.isModified());
        QCOMPARE(d.exportedPrograms().size(), std::size_t{2});

        // Saved and loaded back as they were.
        d.save();
        QVERIFY(!d.isModified());
        Document back;
        back.load(path("p.cppproj"));
        QCOMPARE(back.exportedPrograms(), d.exportedPrograms());

        // Exported again to the same path: one record, the new hash and time, now the last.
        write(src, "DEF INSPECT()\n; changed\nEND\n");
        back.recordExportedPrograms({src}, "kuka-krl", "kuka-kr16-2", kWhen.addSecs(60));
        QCOMPARE(back.exportedPrograms().size(), std::size_t{2});
        QCOMPARE(back.exportedPrograms().back().path, QFileInfo(src).absoluteFilePath());
        QCOMPARE(back.exportedPrograms().back().sha256, sha256("DEF INSPECT()\n; changed\nEND\n"));
        QCOMPARE(back.exportedPrograms().back().timeUtc, QString("2026-12-17T05:41:00Z"));
    }

    void unreadableFileRecordsNothing() {
        Document d;
        const QString ok = write(path("ok.nc"), "G0 X0\n");
        QVERIFY_THROWS_EXCEPTION(geocover::InputError,
                                 d.recordExportedPrograms({ok, path("missing.nc")}, "gcode", {}));
        QVERIFY(d.exportedPrograms().empty());
        QVERIFY(!d.isModified());
    }

    // Files written before programs were recorded have none; an "export" without "programs"
    // is such a file (the writer leaves it out when there are none).
    void oldFilesLoadWithoutRecords() {
        Document d;
        d.save(path("old.cppproj"));
        QFile f(path("old.cppproj"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(!json.value("export").toObject().contains("programs"));
        Document back;
        back.load(path("old.cppproj"));
        QVERIFY(back.exportedPrograms().empty());
    }

    void damagedRecordIsOneMessage() {
        QJsonObject json = projectToJson(ProjectData{});
        QJsonObject post = json.value("export").toObject();
        post.insert("programs", QJsonArray{QJsonObject{{"path", "/x/a.nc"},
                                                       {"post", "gcode"},
                                                       {"robot", ""},
                                                       {"time", "2026-12-17T05:40:00Z"},
                                                       {"sha256", "not a hash"}}});
        json.insert("export", post);
        try {
            projectFromJson(json, "damaged.cppproj", nullptr, nullptr);
            QFAIL("a damaged record was accepted");
        } catch (const geocover::InputError& e) {
            const QString message = QString::fromUtf8(e.what());
            QVERIFY2(message.contains("damaged.cppproj") &&
                         message.contains("export.programs[0].sha256"),
                     qPrintable(message));
            QVERIFY(!message.contains('\n'));
        }
    }
};

QTEST_GUILESS_MAIN(TestDocumentExports)
#include "test_document_exports.moc"
