#include "report/report_sections.h"

#include "geometry/panel_mesh.h"

#include <QFileInfo>
#include <cmath>

namespace geocover::report {
namespace {

using planning::HeatClass;

QString number(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}
QString count(std::size_t n) {
    return QString::number(static_cast<qulonglong>(n));
}
QString vec(const geometry::Vec3& v) {
    return millimetres(v.x()) + ", " + millimetres(v.y()) + ", " + millimetres(v.z());
}
QString axis(const geometry::Vec3& v) {
    return number(v.x(), 4) + ", " + number(v.y(), 4) + ", " + number(v.z(), 4);
}
QString heading(const QString& title, bool newPage = false) {
    return QString(newPage ? "<h2 style=\"page-break-before: always\">" : "<h2>") + escaped(title) +
           "</h2>\n";
}
QString paragraph(const QString& text) {
    return "<p>" + escaped(text) + "</p>\n";
}
QString image(const ReportImage& im, const ImageSource& source, int width) {
    return "<p><img src=\"" + escaped(source(im)) + "\" width=\"" + QString::number(width) +
           "\" alt=\"" + escaped(im.caption) + "\"/><br/>" + escaped(im.caption) + "</p>\n";
}

QString heatName(HeatClass c) {
    switch (c) {
    case HeatClass::OutsideZone:
        return QStringLiteral("outside the zone");
    case HeatClass::Uncoverable:
        return QStringLiteral("uncoverable (X)");
    case HeatClass::Uncovered:
        return QStringLiteral("uncovered (U)");
    case HeatClass::Once:
        return QStringLiteral("covered x1");
    case HeatClass::Twice:
        return QStringLiteral("covered x2");
    case HeatClass::ThreeOrMore:
        return QStringLiteral("covered x3+");
    }
    return {};
}

QString legend() {
    QString html = "<table><tr>";
    for (HeatClass c : {HeatClass::Once, HeatClass::Twice, HeatClass::ThreeOrMore,
                        HeatClass::Uncovered, HeatClass::Uncoverable, HeatClass::OutsideZone}) {
        const auto rgb = planning::heatmapColour(c);
        html += QString("<td style=\"background-color: #%1%2%3\" width=\"14\">&#160;</td>")
                    .arg(rgb[0], 2, 16, QChar('0'))
                    .arg(rgb[1], 2, 16, QChar('0'))
                    .arg(rgb[2], 2, 16, QChar('0'));
        html += "<td>" + escaped(heatName(c)) + "</td>";
    }
    return html + "</tr></table>\n";
}

std::vector<QStringList> regionRows(const std::vector<planning::UncoveredRegion>& regions,
                                    char prefix, const QString& kind) {
    std::vector<QStringList> rows;
    for (std::size_t k = 0; k < regions.size(); ++k) {
        const planning::UncoveredRegion& r = regions[k];
        rows.push_back({QString("%1%2").arg(prefix).arg(k + 1), kind, "=" + millimetres(r.areaMm2),
                        "=" + millimetres(r.centroid.x()), "=" + millimetres(r.centroid.y()),
                        "=" + millimetres(r.centroid.z()), "=" + count(r.faceCount)});
    }
    return rows;
}

std::vector<QStringList> distributionRows(const Distribution& d, int decimals) {
    std::vector<QStringList> rows;
    const double total = d.total();
    for (std::size_t k = 0; k < d.areaMm2.size(); ++k) {
        const double lo = d.lo + d.step * static_cast<double>(k);
        rows.push_back({number(lo, decimals) + " – " + number(lo + d.step, decimals),
                        "=" + millimetres(d.areaMm2[k]),
                        "=" + (total > 0 ? percent(d.areaMm2[k] / total) : QStringLiteral("–"))});
    }
    return rows;
}

} // namespace

QString escaped(const QString& text) {
    return text.toHtmlEscaped();
}

QString projectName(const ReportSource& source) {
    return source.projectPath.isEmpty() ? QStringLiteral("untitled")
                                        : QFileInfo(source.projectPath).fileName();
}

QString table(const QStringList& headers, const std::vector<QStringList>& rows,
              const QString& cssClass) {
    QString html =
        cssClass.isEmpty() ? QStringLiteral("<table>") : "<table class=\"" + cssClass + "\">";
    html += "\n<tr>";
    for (const QString& h : headers)
        html += "<th>" + escaped(h) + "</th>";
    html += "</tr>\n";
    for (const QStringList& row : rows) {
        html += "<tr>";
        for (const QString& cell : row)
            html += cell.startsWith('=')   ? "<td class=\"n\">" + escaped(cell.mid(1)) + "</td>"
                    : cell.startsWith('#') ? "<td class=\"code\">" + escaped(cell.mid(1)) + "</td>"
                                           : "<td>" + escaped(cell) + "</td>";
        html += "</tr>\n";
    }
    return html + "</table>\n";
}

QString facts(const std::vector<std::pair<QString, QString>>& rows) {
    std::vector<QStringList> cells;
    for (const auto& [name, value] : rows)
        cells.push_back({name, value});
    return table({QStringLiteral("Item"), QStringLiteral("Value")}, cells);
}

QString summarySection(const ReportData& r) {
    const planning::CoverageResult& c = r.coverage;
    return "<h1>" + escaped("GeoCover inspection plan report") + "</h1>\n" +
           paragraph("Project: " + (r.source.projectPath.isEmpty() ? QStringLiteral("untitled")
                                                                   : r.source.projectPath)) +
           paragraph("GeoCover " + r.context.programVersion + ". " + r.context.generated) +
           heading(QStringLiteral("Summary")) +
           facts({{"Zone coverage", percent(c.coverage)},
                  {"Coverage of the coverable part", percent(c.coverableCoverage)},
                  {"Viewpoints", count(c.viewpoints)},
                  {"Ideal viewpoint count (zone area / footprint at pf 1)",
                   number(r.idealViewpoints, 1)},
                  {"Mean overlap", number(c.meanOverlap, 2)},
                  {"Zone area (mm²)", millimetres(c.areaMm2)},
                  {"Covered area (mm²)", millimetres(c.coveredAreaMm2)},
                  {"Coverable area (mm²)", millimetres(c.coverableAreaMm2)},
                  {"Uncoverable area (mm²)", millimetres(c.areaMm2 - c.coverableAreaMm2)},
                  {"Uncovered regions", count(c.uncovered.size())},
                  {"Uncoverable regions", count(c.uncoverable.size())},
                  {"Coverage samples", count(c.samples)}});
}

QString panelSection(const ReportData& r) {
    const document::PanelData& panel = r.source.data.panel;
    const geometry::PanelMesh& mesh = *panel.mesh;
    return heading(QStringLiteral("Panel")) +
           facts({{"File", panel.sourcePath},
                  {"SHA-256", panel.sourceSha256.isEmpty() ? QStringLiteral("not recorded")
                                                           : "#" + panel.sourceSha256},
                  {"Units of the source", panel.units},
                  {"Area (mm²)", millimetres(mesh.area())},
                  {"Triangles", count(mesh.faceCount())},
                  {"Vertices", count(mesh.vertexCount())},
                  {"Bounding box min (mm)", vec(mesh.bounds().min)},
                  {"Bounding box max (mm)", vec(mesh.bounds().max)},
                  {"Inspection zone", count(r.zoneFaces) + " triangles, " +
                                          millimetres(r.coverage.areaMm2) + " mm² (" +
                                          (r.source.customZone ? "edited" : "default zone") + ")"},
                  {"Inspected side", r.source.data.outerSideFlipped
                                         ? QStringLiteral("opposite to the face normals")
                                         : QStringLiteral("the face normals' side")}});
}

QString settingsSection(const ReportData& r) {
    const planning::CameraModel& cam = r.source.data.camera;
    const planning::CoverageOptions defaults;
    std::vector<QStringList> sets;
    for (const document::SavedSet& s : r.source.data.sets)
        sets.push_back({s.name, "=" + count(s.nodeCount()),
                        s.origin.criterionId.isEmpty() ? QStringLiteral("–") : s.origin.criterionId,
                        "=" + number(s.origin.projectionFactor, 2)});
    return heading(QStringLiteral("Camera and planning settings")) +
           facts({{"Image (px)", QString("%1 x %2").arg(cam.widthPx).arg(cam.heightPx)},
                  {"Field of view (deg, vertical / horizontal)",
                   number(cam.vfovDeg, 2) + " / " + number(cam.hfovDeg(), 2)},
                  {"Stand-off d0 (mm)", millimetres(cam.standoffMm)},
                  {"Footprint at pf 1 (mm)", millimetres(cam.footprintWidthMm()) + " x " +
                                                 millimetres(cam.footprintHeightMm())},
                  {"Default pf", number(cam.projectionFactor, 2)},
                  {"Search angle (deg)", number(r.source.data.planning.searchAngleDeg, 1)},
                  {"Coverage: max incidence (deg)", number(defaults.maxIncidenceDeg, 1)},
                  {"Coverage: depth band", "d0 x (1 ± " + number(defaults.depthTolerance, 2) + ")"},
                  {"Coverage: occlusion tested", defaults.checkOcclusion ? "yes" : "no"}}) +
           "<p>Saved sets:</p>\n" + table({"Set", "Viewpoints", "Criterion", "pf"}, sets);
}

QString pluginSection(const ReportData& r) {
    std::vector<QStringList> rows;
    for (const PluginEntry& p : r.context.plugins)
        rows.push_back({p.id, p.kind, p.version, p.state});
    return heading(QStringLiteral("Plugins")) +
           (rows.empty() ? paragraph(QStringLiteral("No plugins were loaded."))
                         : table({"Plugin", "Kind", "Version", "State"}, rows));
}

QString viewsSection(const ReportData& r, const ImageSource& source) {
    QString html = heading(QStringLiteral("Heat map"), true) + legend();
    for (std::size_t k = 0; k < r.views.size(); ++k) {
        if (k > 1) // the plan view with one oblique view a page, then one a page
            html += "<div style=\"page-break-before: always\"></div>\n";
        html += image(r.views[k], source, k == 0 ? 620 : 560);
    }
    return html +
           paragraph(QStringLiteral("Outlined: the boundaries of uncovered and uncoverable "
                                    "patches; labels U (uncovered) and X (uncoverable) number the "
                                    "regions of at least 0.1 % of the zone as in the table below, "
                                    "on each region near its centroid."));
}

QString regionSection(const ReportData& r) {
    std::vector<QStringList> rows = regionRows(r.coverage.uncovered, 'U', "uncovered");
    for (QStringList& row : regionRows(r.coverage.uncoverable, 'X', "uncoverable"))
        rows.push_back(std::move(row));
    return heading(QStringLiteral("Uncovered and uncoverable regions"), true) +
           (rows.empty() ? paragraph(QStringLiteral("None: every part of the zone is covered."))
                         : table({"Region", "Kind", "Area (mm²)", "Centroid x (mm)",
                                  "Centroid y (mm)", "Centroid z (mm)", "Faces"},
                                 rows));
}

QString distributionSection(const ReportData& r, const ImageSource& source) {
    std::vector<QStringList> overlap;
    const std::vector<double>& h = r.coverage.overlapHistogramMm2;
    for (std::size_t k = 0; k < h.size(); ++k)
        overlap.push_back({k + 1 == h.size() && k > 1 ? QString("%1 or more").arg(k) : count(k),
                           "=" + millimetres(h[k]),
                           "=" + (r.coverage.areaMm2 > 0 ? percent(h[k] / r.coverage.areaMm2)
                                                         : QStringLiteral("–"))});
    return heading(QStringLiteral("Overlap, incidence and stand-off"), true) +
           table({"Seen by viewpoints", "Area (mm²)", "Share of zone"}, overlap) +
           image(r.plots.at(0), source, 520) +
           paragraph(QStringLiteral("Incidence and stand-off: per covered triangle, from the "
                                    "camera that frames its centroid most centrally.")) +
           image(r.plots.at(1), source, 520) +
           table({"Incidence (deg)", "Area (mm²)", "Share"}, distributionRows(r.incidenceDeg, 0)) +
           image(r.plots.at(2), source, 520) +
           table({"Stand-off (mm)", "Area (mm²)", "Share"}, distributionRows(r.standoffMm, 1));
}

QString viewpointSection(const ReportData& r) {
    const auto& cell = r.source.data.cell;
    // The check of this very cell only (the snapshot's answers were computed for its sets).
    const document::CellReachability* reach =
        r.source.reach && cell && r.source.reach->cell.sameButSimulation(*cell)
            ? r.source.reach.get()
            : nullptr;
    std::vector<QStringList> rows;
    std::size_t n = 0;
    const auto& sets = r.source.worldPlan.sets;
    for (std::size_t s = 0; s < sets.size(); ++s)
        for (std::size_t k = 0; k < sets[s].nodes.size(); ++k) {
            const planning::Node& node = sets[s].nodes[k];
            QStringList row{"=" + count(++n),
                            sets[s].name,
                            "=" + QString::number(node.index.i),
                            "=" + QString::number(node.index.j),
                            vec(node.viewpoint.position),
                            axis(node.viewpoint.axis)};
            if (reach) {
                const robot::ViewpointReach* v = s < r.source.data.sets.size()
                                                     ? reach->find(r.source.data.sets[s].id, k)
                                                     : nullptr;
                QStringList joints;
                if (v && v->reachable())
                    for (const double q : v->joints)
                        joints << number(q * 180.0 / M_PI, 1);
                row << (v ? QString::fromLatin1(robot::reachStatusName(v->status).data())
                          : QStringLiteral("-"))
                    << joints.join(QStringLiteral(" "));
            }
            rows.push_back(row);
        }
    QString about = count(n) + " viewpoints, world coordinates (camera position in mm, optical "
                               "axis as a unit vector).";
    if (reach)
        about += " Reachability by " + cell->robotName() + " (solver " + reach->robot.solverId +
                 "): " + count(std::size_t(reach->reachable())) + " of " +
                 count(std::size_t(reach->total())) +
                 " reachable; joints in degrees, the robot's own convention.";
    else if (cell)
        about += " The robot cell (" + cell->robotName() +
                 ") was not checked: no reachability in this report.";
    else
        about += " The project has no robot cell.";
    QStringList headers{"#", "Set", "i", "j", "Camera position (mm)", "Optical axis"};
    if (reach)
        headers << "Reach"
                << "Joints (°)";
    return heading(QStringLiteral("Viewpoints"), true) + paragraph(about) +
           table(headers, rows, QStringLiteral("small"));
}

QString degreesList(const robot::JointVector& q) {
    QStringList out;
    for (const double v : q)
        out << number(v * 180.0 / M_PI, 1);
    return out.join(QStringLiteral(", "));
}

// The program the robot cell runs over the travel path, as the Document simulated it: the
// figures an engineer checks before the program goes to the cell, and the settings behind them.
QString robotProgramPart(const ReportData& r) {
    const std::optional<document::RobotCell>& cell = r.source.data.cell;
    if (!cell)
        return {};
    const document::CellSimulation* sim = r.source.simulation && r.source.simulation->cell == *cell
                                              ? r.source.simulation.get()
                                              : nullptr;
    if (!sim)
        return paragraph("The robot cell's program (" + cell->robotName() +
                         ") was not simulated for this report" +
                         (r.travel ? QStringLiteral(".") : QStringLiteral(": no travel path.")));
    const motion::SimulationResult& res = sim->result;
    const motion::CollisionOptions& c = sim->collision;
    const motion::SimulationSettings& s = sim->settings;
    QString html = paragraph(
        "The program " + cell->robotName() +
        " runs over the travel path, simulated: joint solutions, collisions with the placed "
        "panel, the floor and itself, and the cycle time (move times, dwell and trigger).");
    html += facts(
        {{"Robot", cell->robotName()},
         {"Simulated cycle time (s)", number(res.cycleTimeS, 1)},
         {"Robot moves", count(res.moves.size())},
         {"Moves with a contact", count(static_cast<std::size_t>(res.collisions))},
         {"Configuration flips", count(static_cast<std::size_t>(sim->flips()))},
         {"Smallest clearance (mm)",
          std::isfinite(res.minClearanceMm) ? number(res.minClearanceMm, 1) : QStringLiteral("–")},
         {"Viewpoints passed over", count(static_cast<std::size_t>(sim->unreachable()))}});
    const geometry::Vec3& box = c.camera.size;
    html += paragraph(
        "Simulation settings: margin " + number(c.marginMm, 1) + " mm; floor " +
        (c.withFloor ? "at z = " + millimetres(c.floorZ) + " mm" : QStringLiteral("not checked")) +
        "; camera body " + number(box.x(), 0) + " × " + number(box.y(), 0) + " × " +
        number(box.z(), 0) + " mm; home " + degreesList(s.home) + "°; approach " +
        number(s.approachMm, 0) + " mm at " + number(s.approachSpeedMmS, 0) + " mm/s; dwell " +
        number(s.dwellS, 2) + " s; trigger " + number(s.triggerS, 2) + " s.");
    return html;
}

QString travelSection(const ReportData& r) {
    QString html = heading(QStringLiteral("Travel and programs"));
    if (r.travel)
        html += facts({{"Travel planner", r.travel->planner},
                       {"Viewpoints visited", count(r.travel->path.order.size())},
                       {"Path length (mm)", millimetres(r.travel->path.lengthMm)},
                       {"Cycle time (s)", number(r.travel->path.cycleTimeS, 1)},
                       {"Moves", count(r.travel->path.moves)},
                       {"Links lifted over the safe plane", count(r.travel->path.liftedLinks)}});
    else
        html += paragraph(QStringLiteral("No travel path planned in the project."));
    html += robotProgramPart(r);
    // Two tables: the hash beside four more columns would squeeze them unreadably narrow.
    std::vector<QStringList> recorded, hashes;
    for (const RecordedProgram& p : r.recordedPrograms) {
        const QString file = QFileInfo(p.record.path).fileName();
        recorded.push_back({file, p.record.postId,
                            p.record.robot.isEmpty() ? QStringLiteral("–") : p.record.robot,
                            p.record.timeUtc, p.onDisk});
        hashes.push_back({file, "#" + p.record.sha256});
    }
    html +=
        recorded.empty()
            ? paragraph(QStringLiteral("The project records no exported programs."))
            : paragraph(QStringLiteral("Exported programs recorded in the project; on disk: "
                                       "whether the file still has the recorded SHA-256.")) +
                  table({"Program file", "Post", "Robot", "Exported (UTC)", "On disk"}, recorded) +
                  table({"Program file", "Recorded SHA-256"}, hashes);
    std::vector<QStringList> programs;
    for (const ProgramFile& p : r.context.programs)
        programs.push_back({p.path, "#" + p.sha256});
    if (!programs.empty())
        html += table({"Program file named for this report", "SHA-256"}, programs);
    return html;
}

} // namespace geocover::report
