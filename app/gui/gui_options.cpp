#include "gui/gui_options.h"

#include "geometry/error.h"
#include "samples/samples.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cmath>

namespace geocover::gui {
namespace {

[[noreturn]] void refuse(const QString& message) {
    throw InputError(("geocover: " + message).toStdString());
}

geometry::Vec3 parsePoint(const QString& text) {
    const QStringList parts = text.split(',');
    geometry::Vec3 p;
    bool ok = parts.size() == 3;
    for (int k = 0; ok && k < 3; ++k) {
        p[k] = parts[k].trimmed().toDouble(&ok);
        ok = ok && std::isfinite(p[k]);
    }
    if (!ok)
        refuse(QStringLiteral("--start: expected X,Y,Z in millimetres, got '%1'").arg(text));
    return p;
}

} // namespace

GuiOptions parseGuiOptions(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "GuiOptions", "GeoCover: camera viewpoints and robot paths for NDT inspection."));
    const QCommandLineOption help(QStringList{"h", "help"}, "Show this help.");
    const QCommandLineOption version("version", "Show the version.");
    const QCommandLineOption sample("sample", "Open a built-in reference panel.", "NAME");
    const QCommandLineOption start("start", "Start point of a session (mm, panel frame).",
                                   "X,Y,Z");
    const QCommandLineOption angle("angle", "Start direction of that session (degrees).", "DEG");
    const QCommandLineOption preview("preview", "Generate the preview after loading.");
    const QCommandLineOption screenshot("screenshot", "Write the window to a PNG and exit.",
                                        "FILE.png");
    const QCommandLineOption language("lang", "User interface language (en, de, fr).", "LANG");
    parser.addOptions({help, version, sample, start, angle, preview, screenshot, language});
    parser.addPositionalArgument("file", "A .cppproj project or a mesh to import.",
                                 "[PROJECT.cppproj | MESH]");
    if (!parser.parse(arguments))
        refuse(parser.errorText());
    if (parser.isSet(help))
        throw GuiOptionsHelp{parser.helpText()};
    if (parser.isSet(version))
        throw GuiOptionsHelp{QStringLiteral("geocover %1\n").arg(GEOCOVER_VERSION)};

    GuiOptions options;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        refuse(QStringLiteral("expected at most one file, got %1").arg(positional.size()));
    options.file = positional.value(0);
    options.sample = parser.value(sample);
    if (!options.sample.isEmpty() && !samples::isSampleName(options.sample.toStdString()))
        refuse(QStringLiteral("--sample: unknown panel '%1'").arg(options.sample));
    if (!options.sample.isEmpty() && !options.file.isEmpty())
        refuse(QStringLiteral("give either a file or --sample, not both"));
    if (parser.isSet(start))
        options.start = parsePoint(parser.value(start));
    if (parser.isSet(angle)) {
        bool ok = false;
        const double a = parser.value(angle).toDouble(&ok);
        if (!ok || !std::isfinite(a))
            refuse(QStringLiteral("--angle: expected degrees, got '%1'").arg(parser.value(angle)));
        options.angleDeg = a;
    }
    options.preview = parser.isSet(preview);
    options.screenshot = parser.value(screenshot);
    options.language = parser.value(language);
    if (!options.language.isEmpty() && !QStringList{"en", "de", "fr"}.contains(options.language))
        refuse(QStringLiteral("--lang: expected en, de or fr, got '%1'").arg(options.language));
    return options;
}

} // namespace geocover::gui
