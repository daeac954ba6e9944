// Exported programs in the report (issue 17): `geocover-cli export P.cppproj --record` records
// the files it wrote in the project (path, post, robot, time, SHA-256), atomically; without
// --record the project file is left as it was; the report lists each recorded file and says
// whether the file on disk still has that SHA-256 (unchanged, changed, missing).

#include "support/cli_runner.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = geocover::testing::CliRun;

Run cli(const QStringList& args) {
    return geocover::testing::runCli(args, 300000);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString sha256(const QString& path) {
    return QString::fromLatin1(
        QCryptographicHash::hash(readAll(path), QCryptographicHash::Sha256).toHex());
}

} // namespace

class TestReportPrograms : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    // The report's rows of a recorded program file: name, post, robot, time, on disk; and its
    // recorded hash (returned).
    QString programRow(const QString& file, const QString& onDisk) {
        const Run r = cli({"report", path("plate.cppproj"), "--html", "-o", path("r.html")});
        if (r.status != 0)
            return QString::fromUtf8(r.err);
        const QString html = QString::fromUtf8(readAll(path("r.html")));
        const QString name = QRegularExpression::escape(file);
        const QRegularExpression row("<tr><td>" + name +
                                     "</td><td>kuka-krl</td><td>–</td><td>[0-9T:Z-]+</td><td>" +
                                     onDisk + "</td></tr>");
        const QRegularExpression hash("<tr><td>" + name +
                                      "</td><td class=\"code\">([0-9a-f]{64})</td></tr>");
        const QRegularExpressionMatch m = hash.match(html);
        if (!row.match(html).hasMatch() || !m.hasMatch())
            return QStringLiteral("no row: ") + row.pattern();
        return m.captured(1);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        QCOMPARE(cli({"sample", "flat-plate", "-o", path("plate.stl")}).status, 0);
        const Run made = cli({"project", "new", "--panel", path("plate.stl"), "--start", "0,0,0",
                              "--criterion", "indirect", "-o", path("plate.cppproj")});
        QVERIFY2(made.status == 0, made.err.constData());
        const Run planned = cli({"project", "run", path("plate.cppproj")});
        QVERIFY2(planned.status == 0, planned.err.constData());
    }

    void exportLeavesTheProjectAloneUnlessAsked() {
        const QByteArray before = readAll(path("plate.cppproj"));
        const Run plain =
            cli({"export", path("plate.cppproj"), "--post", "kuka-krl", "-o", path("PLAIN.src")});
        QVERIFY2(plain.status == 0, plain.err.constData());
        QCOMPARE(readAll(path("plate.cppproj")), before);
        QVERIFY(!QJsonDocument::fromJson(plain.out).object().contains("recorded_in"));
        QVERIFY(programRow("PLAIN.src", "unchanged").startsWith("no row"));

        // --record needs a project to record in: a usage error, nothing written.
        const Run wrong = cli({"export", path("plate.stl"), "--post", "kuka-krl", "--record", "-o",
                               path("WRONG.src")});
        QCOMPARE(wrong.status, 1); // a usage error
        QVERIFY2(wrong.err.contains("--record needs a project"), wrong.err.constData());
        QVERIFY(!QFile::exists(path("WRONG.src")));
    }

    void recordedProgramsAreCheckedOnDisk() {
        const Run r = cli({"export", path("plate.cppproj"), "--post", "kuka-krl", "--record", "-o",
                           path("INSPECT.src")});
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value("recorded_in").toString(),
                 QFileInfo(path("plate.cppproj")).absoluteFilePath());
        // In the project: both files KUKA's post writes, with their hashes now.
        const QJsonArray programs = QJsonDocument::fromJson(readAll(path("plate.cppproj")))
                                        .object()
                                        .value("export")
                                        .toObject()
                                        .value("programs")
                                        .toArray();
        QCOMPARE(programs.size(), 2);
        for (const QString& file : {QStringLiteral("INSPECT.src"), QStringLiteral("INSPECT.dat")}) {
            bool found = false;
            for (const auto& v : programs) {
                const QJsonObject p = v.toObject();
                if (p.value("path").toString() != QFileInfo(path(file)).absoluteFilePath())
                    continue;
                found = true;
                QCOMPARE(p.value("post").toString(), QString("kuka-krl"));
                QCOMPARE(p.value("robot").toString(), QString());
                QCOMPARE(p.value("sha256").toString(), sha256(path(file)));
                QVERIFY(QDateTime::fromString(p.value("time").toString(), Qt::ISODate).isValid());
            }
            QVERIFY2(found, qPrintable(file));
        }
        QCOMPARE(programRow("INSPECT.src", "unchanged"), sha256(path("INSPECT.src")));
        QCOMPARE(programRow("INSPECT.dat", "unchanged"), sha256(path("INSPECT.dat")));

        const QString recorded = sha256(path("INSPECT.src"));
        {
            QFile f(path("INSPECT.src"));
            QVERIFY(f.open(QIODevice::Append));
            f.write("; edited by hand\n");
        }
        QCOMPARE(programRow("INSPECT.src", "changed"), recorded); // the recorded hash, not now's
        QVERIFY(QFile::remove(path("INSPECT.dat")));
        QVERIFY(!programRow("INSPECT.dat", "missing").startsWith("no row"));
    }
};

QTEST_GUILESS_MAIN(TestReportPrograms)
#include "test_report_programs.moc"
