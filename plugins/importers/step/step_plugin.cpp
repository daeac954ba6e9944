#include "step_plugin.h"

#include "cad_reader.h"
#include "geometry/error.h"
#include "occt_progress.h"
#include "shape_tessellator.h"

#include <Message_ProgressScope.hxx>
#include <QFileInfo>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <algorithm>
#include <numbers>
#include <utility>

namespace geocover::plugins::step {

namespace {

using pluginapi::ParameterSpec;

// Below this fraction of the model size a finer tolerance only multiplies triangles: it keeps
// the triangle count bounded (about 1e5 for a sphere) whatever the user types.
constexpr double kFinestRelativeDeflection = 1e-5;

[[noreturn]] void fail(const QString& path, const QString& reason) {
    throw InputError((filePrefix(path) + reason).toStdString());
}

TessellationOptions tessellationOptions(const pluginapi::ParameterValues& values, double diagonal) {
    const double absolute = values.value(QStringLiteral("linear_deflection")).toDouble();
    const double relative = values.value(QStringLiteral("relative_deflection")).toDouble();
    double linear = absolute;
    if (relative > 0.0)
        linear = std::min(linear, relative * diagonal);
    linear = std::max(linear, kFinestRelativeDeflection * diagonal);
    TessellationOptions options;
    options.linearDeflection = linear;
    options.angularDeflection =
        values.value(QStringLiteral("angular_deflection")).toDouble() * std::numbers::pi / 180.0;
    options.areaTolerance = values.value(QStringLiteral("area_tolerance")).toDouble() / 100.0;
    return options;
}

bool hasFaces(const TopoDS_Shape& shape) {
    return TopExp_Explorer(shape, TopAbs_FACE).More();
}

} // namespace

QStringList StepImporterPlugin::fileExtensions() const {
    return {QStringLiteral("step"), QStringLiteral("stp"), QStringLiteral("iges"),
            QStringLiteral("igs")};
}

QString StepImporterPlugin::formatName() const {
    return QStringLiteral("STEP/IGES");
}

pluginapi::ParameterSchema StepImporterPlugin::parameters() const {
    using Type = ParameterSpec::Type;
    // Defaults for a panel the camera inspects, not for a CAD viewer: docs/performance.md
    // ("STEP import") derives them from the footprint and the area budget.
    return {
        {.key = QStringLiteral("linear_deflection"),
         .type = Type::Double,
         .defaultValue = 1.0,
         .minimum = 1e-4,
         .maximum = 1e3,
         .unit = QStringLiteral("mm"),
         .description = QStringLiteral("largest distance between the mesh and the CAD surface")},
        {.key = QStringLiteral("relative_deflection"),
         .type = Type::Double,
         .defaultValue = 2.5e-4,
         .minimum = 0.0,
         .maximum = 0.1,
         .description = QStringLiteral("the same as a fraction of the model's bounding-box "
                                       "diagonal; the finer of the two applies (0: "
                                       "linear_deflection only)")},
        {.key = QStringLiteral("angular_deflection"),
         .type = Type::Double,
         .defaultValue = 5.0,
         .minimum = 0.5,
         .maximum = 60.0,
         .unit = QStringLiteral("deg"),
         .description = QStringLiteral("largest angle between the normals of neighbouring "
                                       "triangles")},
        {.key = QStringLiteral("area_tolerance"),
         .type = Type::Double,
         .defaultValue = 0.05,
         .minimum = 0.0,
         .maximum = 10.0,
         .unit = QStringLiteral("%"),
         .description = QStringLiteral("largest difference between the mesh's area and the "
                                       "exact CAD area: the mesh is refined until it holds "
                                       "(0: no check)")},
    };
}

geometry::TriangleMesh
StepImporterPlugin::importFile(const QString& path,
                               const pluginapi::ParameterValues& values) const {
    return importMonitored(path, values, {});
}

geometry::TriangleMesh
StepImporterPlugin::importMonitored(const QString& path, const pluginapi::ParameterValues& values,
                                    const pluginapi::ImportMonitor& monitor) const {
    // Callers are meant to pass validated values; checking again is cheap and keeps a direct
    // call from feeding OpenCASCADE a zero or negative tolerance.
    const pluginapi::ParameterValues checked =
        pluginapi::validateParameters(parameters(), values, QStringLiteral("step"));
    const std::optional<CadFormat> format = cadFormatForExtension(QFileInfo(path).suffix());
    if (!format)
        fail(path, QStringLiteral("not a STEP or IGES file name (.step, .stp, .iges, .igs)"));

    const Handle(MonitorProgress) progress = new MonitorProgress(monitor);
    progress->throwIfCancelled();
    geometry::TriangleMesh mesh;
    {
        // Parsing reports nothing in OCCT 7.6; the transfer and, above all, the meshing do.
        Message_ProgressScope scope(progress->Start(), "Import", 100);
        const TopoDS_Shape shape = readCadFile(path, *format, scope.Next(10));
        progress->throwIfCancelled();
        if (!hasFaces(shape))
            fail(path, QStringLiteral("holds no surfaces to mesh (only curves or points)"));
        try {
            TessellationResult result = tessellateShape(
                shape, tessellationOptions(checked, shapeDiagonal(shape)), scope.Next(90));
            if (result.mesh.empty())
                fail(path, QStringLiteral("OpenCASCADE could not mesh any of its %1 faces")
                               .arg(result.faces));
            mesh = std::move(result.mesh);
        } catch (const Standard_Failure& failure) {
            // A break inside OCCT may surface as a failure of the half-done step.
            progress->throwIfCancelled();
            fail(path, occtFailureText(failure));
        }
    }
    // A Cancel that came after the last poll still means the user no longer wants the result.
    progress->throwIfCancelled();
    progress->finish();
    return mesh;
}

} // namespace geocover::plugins::step
