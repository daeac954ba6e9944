// File → Export Program records what it wrote in the project (issue 17), offscreen: every file
// with its absolute path, the post-processor, the cell's robot, the UTC time and the SHA-256 the
// file has (hashed here independently); the project is then modified, a save keeps the record
// and reopening gives it back; File → Export Report lists each file as unchanged, and as
// changed once the file on disk is edited.

#include "document/document.h"
#include "geometry/mesh.h"
#include "geometry/panel_mesh.h"
#include "gui/report_exporter.h"
#include "gui_fixtures.h"
#include "planning/viewpoint.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::gui;

namespace {

QByteArray sha256(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly)
               ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()
               : QByteArray();
}

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// Three viewpoints 300 mm straight above upward faces near the plate's low-x end.
document::SavedSet nearSet(const geometry::TriangleMesh& mesh, double* xmin) {
    std::vector<geometry::Vec3> up;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        if (geometry::faceNormal(mesh, f).z() > 0.99) {
            geometry::Vec3 c = geometry::Vec3::Zero();
            for (const auto v : mesh.triangles[f])
                c += mesh.positions[static_cast<std::size_t>(v)] / 3.0;
            up.push_back(c);
        }
    *xmin = up.front().x();
    for (const geometry::Vec3& c : up)
        *xmin = std::min(*xmin, c.x());
    auto nodes = std::make_shared<document::SetNodes>();
    for (const geometry::Vec3& c : up) {
        if (c.x() >= *xmin + 150.0 || nodes->nodes.size() == 3)
            continue;
        planning::Node n;
        n.index = {static_cast<int>(nodes->nodes.size()), 0};
        n.position = c;
        n.normal = geometry::Vec3::UnitZ();
        n.tangent = geometry::Vec3::UnitX();
        n.binormal = geometry::Vec3::UnitY();
        n.viewpoint = planning::viewpointAt(n.position, n.normal, n.tangent, n.binormal, 300.0);
        n.leaf = true;
        nodes->nodes.push_back(n);
    }
    document::SavedSet set;
    set.name = QStringLiteral("near");
    set.origin.criterionId = QStringLiteral("direct");
    set.nodes = std::move(nodes);
    set.stats.nodes = set.nodes->nodes.size();
    return set;
}

} // namespace

class TestGuiExportRecord : public QObject {
    Q_OBJECT
    test::ScriptedPrompts m_prompts;
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    // File → Export Report as XHTML; the rows of the recorded-programs table by file name.
    QString reportOnDisk(MainWindow& window, const QString& html, const QString& file) {
        m_prompts.files.enqueue(html);
        window.actions().exportReport->trigger();
        window.findChild<ReportExporter*>()->waitForFinished();
        if (!m_prompts.errors.isEmpty())
            return m_prompts.errors.join('\n');
        // <tr><td>file</td><td>post</td><td>robot</td><td>time</td><td>on disk</td></tr>
        const QRegularExpression row("<tr><td>" + QRegularExpression::escape(file) +
                                     "</td>(?:<td>[^<]*</td>){3}<td>([a-z]+)</td></tr>");
        const auto m = row.match(readText(html));
        return m.hasMatch() ? m.captured(1) : QStringLiteral("no row");
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
    }

    void exportIsRecordedSavedAndChecked() {
        auto window = std::make_unique<MainWindow>();
        window->setPrompts(m_prompts.prompts());
        window->openSample(QStringLiteral("flat-plate"));
        QVERIFY(window->waitForIdle());
        document::Document& doc = window->document();
        double xmin = 0.0;
        const document::SavedSet set = nearSet(doc.panelMesh()->mesh(), &xmin);
        QCOMPARE(set.nodes->nodes.size(), std::size_t(3));
        const geometry::Vec3 first = set.nodes->nodes.front().position;
        document::RobotCell cell; // a KR 16 within reach of the three (test_gui_robot_export)
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.mount[2] = 150.0;
        cell.base = {xmin - 800.0, first.y(), first.z() - 400.0, 0, 0, 0};
        doc.setCell(cell);
        doc.addSet(set);
        window->actions().planPath->trigger();
        QVERIFY(!doc.travelSettings().result.isEmpty());
        QVERIFY(doc.exportedPrograms().empty());

        doc.undoStack()->setClean();
        QVERIFY(!doc.isModified());
        const QDateTime before = QDateTime::currentDateTimeUtc().addSecs(-1);
        m_prompts.files.enqueue(path("cell.src"));
        window->actions().exportProgram->trigger();
        const QDateTime after = QDateTime::currentDateTimeUtc().addSecs(1);
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(doc.isModified()); // not an undo step, but the next save must keep it

        const std::vector<document::ExportedProgram> records = doc.exportedPrograms();
        QCOMPARE(records.size(), std::size_t(2)); // KRL: the .src and its .dat
        QStringList names;
        for (const document::ExportedProgram& p : records) {
            names << QFileInfo(p.path).fileName();
            QVERIFY2(QFileInfo(p.path).isAbsolute(), qPrintable(p.path));
            QCOMPARE(p.postId, doc.exportSettings().postId);
            QCOMPARE(p.postId, QStringLiteral("kuka-krl"));
            QCOMPARE(p.robot, QStringLiteral("kuka-kr16-2"));
            const QDateTime when = QDateTime::fromString(p.timeUtc, Qt::ISODate);
            QVERIFY2(when.isValid() && p.timeUtc.endsWith('Z'), qPrintable(p.timeUtc));
            QVERIFY(when >= before && when <= after);
            QCOMPARE(p.sha256.toLatin1(), sha256(p.path));
        }
        names.sort();
        QCOMPARE(names, (QStringList{"cell.dat", "cell.src"}));

        m_prompts.files.enqueue(path("cell.cppproj"));
        window->actions().saveAs->trigger();
        QVERIFY(!doc.isModified());
        doc.undoStack()->setClean();
        window.reset();

        auto reopened = std::make_unique<MainWindow>();
        reopened->setPrompts(m_prompts.prompts());
        QVERIFY(reopened->openPath(path("cell.cppproj")) && reopened->waitForIdle());
        QVERIFY(reopened->document().exportedPrograms() == records);

        QCOMPARE(reportOnDisk(*reopened, path("report.html"), "cell.src"),
                 QStringLiteral("unchanged"));
        QFile src(path("cell.src"));
        QVERIFY(src.open(QIODevice::Append));
        QVERIFY(src.write("; edited on the shop floor\n") > 0);
        src.close();
        QCOMPARE(reportOnDisk(*reopened, path("edited.html"), "cell.src"),
                 QStringLiteral("changed"));
        QCOMPARE(reportOnDisk(*reopened, path("edited.html"), "cell.dat"),
                 QStringLiteral("unchanged"));
        reopened->document().undoStack()->setClean();
    }
};

QTEST_MAIN(TestGuiExportRecord)
#include "test_gui_export_record.moc"
