#pragma once

#include "document/cell_reachability.h"
#include "document/cell_simulation.h"
#include "document/path_json.h"
#include "document/plan.h"
#include "document/project_data.h"
#include "planning/coverage.h"
#include "report/panel_render.h"

#include <QImage>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

/// The inspection plan report (README, "The inspection plan report"): what a project's plan
/// achieves, gathered once into plain data that the PDF and the HTML writers both lay out.
namespace geocover::document {
class Document;
}
namespace geocover::planning {
class CoverageModelCache;
}

namespace geocover::report {

/// A snapshot of a project, taken on the document's thread so the report can be built on a
/// worker thread (the Document itself is not thread-safe).
struct ReportSource {
    document::ProjectData data;
    QString projectPath;      ///< empty for an untitled project
    document::Plan panelPlan; ///< saved sets in panel coordinates (coverage)
    document::Plan worldPlan; ///< the same in world coordinates (the viewpoint table)
    planning::FaceMask zone;  ///< the document's inspection zone
    bool customZone = false;  ///< the engineer edited the zone (else the default)
    /// The robot cell's last reachability check of these sets (null: none, or no cell).
    std::shared_ptr<const document::CellReachability> reach;
    /// The robot cell's last simulation of the travel path (null: none, or no cell).
    std::shared_ptr<const document::CellSimulation> simulation;
    /// The document's kept coverage samples (null: the report builds its own): a report made
    /// after Evaluate Coverage or automatic coverage does not sample the panel again.
    std::shared_ptr<planning::CoverageModelCache> coverageModels;
};

/// The snapshot of a document (call on the document's thread).
ReportSource snapshotOf(const document::Document& document);

/// A loaded plugin as the report lists it.
struct PluginEntry {
    QString id, kind, version, state;
};

/// A program file named by the caller (`report --program`), listed with its SHA-256 now.
struct ProgramFile {
    QString path, sha256;
};

/// A program file the project recorded when it was exported, and whether the file on disk
/// still has the recorded SHA-256.
struct RecordedProgram {
    document::ExportedProgram record;
    QString onDisk; ///< "unchanged", "changed" or "missing"
};

/// "Generated <UTC date and time> on <host>.": ReportContext::generated for a report made now.
QString generatedNow();

/// What the caller knows that the project does not.
struct ReportContext {
    QString programVersion;
    /// The only line that differs between two reports of the same project: date and host.
    QString generated;
    std::vector<PluginEntry> plugins;
    std::vector<ProgramFile> programs;
    /// Draws the oblique views instead of the software renderer (the workstation's Qt 3D frame,
    /// app/gui/report_pictures.h); empty, or a picture it cannot draw: the software renderer.
    /// The plan view is always the software one: its exact colours are a measurement.
    PanelRenderer panelRenderer;
    QString panelRendererName; ///< as the captions name it, e.g. "Qt 3D"
};

/// Area-weighted distribution in equal bins [lo + k·step, lo + (k+1)·step).
struct Distribution {
    double lo = 0.0, step = 1.0;
    std::vector<double> areaMm2;
    double total() const;
};

/// One picture of the panel with its caption.
struct ReportImage {
    QString name; ///< resource name, unique in the report
    QString caption;
    QImage image;
};

struct ReportData {
    ReportSource source;
    ReportContext context;
    planning::CoverageResult coverage;
    std::size_t zoneFaces = 0;
    double idealViewpoints = 0.0; ///< zone area over one footprint at pf 1 (the paper's)
    Distribution incidenceDeg, standoffMm;
    std::optional<document::TravelResult> travel;  ///< the project's last travel plan
    std::vector<RecordedProgram> recordedPrograms; ///< the project's exports, checked on disk
    std::vector<ReportImage> views;
    std::vector<ReportImage> plots;
};

/// Called with 0..1 between stages; returning false cancels (buildReport throws Cancelled).
using ReportProgress = std::function<bool(double)>;

/// Evaluates the coverage of the saved sets over the project's inspection zone on its inspected
/// side (as Evaluate Coverage does), the viewing distributions, and renders the panel views and
/// plots. Throws InputError without a panel or without saved viewpoints.
ReportData buildReport(ReportSource source, ReportContext context,
                       const ReportProgress& progress = {});

} // namespace geocover::report
