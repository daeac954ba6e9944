#include "cli_support.h"

#include "geometry/error.h"
#include "host/panel_import.h"
#include "host/plugin_manager.h"
#include "io/units.h"

#include <QJsonDocument>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace geocover::cli {

CliContext::CliContext(QStringList arguments) : m_arguments(std::move(arguments)) {}
CliContext::~CliContext() = default;

const host::PluginManager& CliContext::plugins() {
    if (!m_plugins) {
        m_plugins = std::make_unique<host::PluginManager>();
        m_plugins->discover();
    }
    return *m_plugins;
}

namespace {

/// One option as the parser lists it.
struct ListedOption {
    QStringList names;  ///< without dashes, as given to QCommandLineOption
    QString valueName;  ///< empty for a flag
    QString description;
};

const QString kHelpName = QStringLiteral("help");

// QCommandLineParser keeps its option list private; its help text is the one public view of it:
// one line per option beginning "  -" ("-o, --output <PLAN.json>  Plan file to write."), the
// description continued on deeper-indented lines.
std::vector<ListedOption> listedOptions(const QCommandLineParser& parser) {
    std::vector<ListedOption> options;
    for (const QString& line : parser.helpText().split('\n')) {
        if (line.startsWith(QLatin1String("  -"))) {
            ListedOption option;
            const QStringList tokens = line.split(' ', Qt::SkipEmptyParts);
            qsizetype k = 0;
            for (; k < tokens.size(); ++k) {
                QString token = tokens[k];
                if (!option.valueName.isEmpty() || !token.startsWith('-')) {
                    if (option.valueName.isEmpty() && token.startsWith('<') &&
                        token.endsWith('>')) {
                        option.valueName = token.mid(1, token.size() - 2);
                        continue;
                    }
                    break;
                }
                if (token.endsWith(','))
                    token.chop(1);
                option.names << token.mid(token.startsWith(QLatin1String("--")) ? 2 : 1);
            }
            option.description = tokens.mid(k).join(' ');
            options.push_back(std::move(option));
        } else if (!options.empty() && line.startsWith(QLatin1String("   ")) &&
                   !line.trimmed().isEmpty()) {
            options.back().description += ' ' + line.trimmed();
        }
    }
    return options;
}

QString dashed(const QString& name) {
    return (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
}

bool mentions(const QString& usage, const QString& name) {
    const QRegularExpression word("(?<![\\w-])" + QRegularExpression::escape(dashed(name)) +
                                  "(?![\\w-])");
    return word.match(usage).hasMatch();
}

void addHelpOption(QCommandLineParser& parser) {
    // -h as well unless the command already uses it for something else.
    if (!parser.addOption(QCommandLineOption({QStringLiteral("h"), kHelpName},
                                             QStringLiteral("Show this help and exit."))))
        parser.addOption(QCommandLineOption(kHelpName, QStringLiteral("Show this help and exit.")));
}

} // namespace

QString completeUsage(const QCommandLineParser& parser, const QString& usage) {
    QString complete = usage;
    for (const ListedOption& option : listedOptions(parser)) {
        if (option.names.contains(kHelpName) ||
            std::any_of(option.names.begin(), option.names.end(),
                        [&](const QString& name) { return mentions(usage, name); }))
            continue;
        complete += " [" + dashed(option.names.last()) +
                    (option.valueName.isEmpty() ? QString() : ' ' + option.valueName) + ']';
    }
    return complete;
}

QString helpText(const QCommandLineParser& parser, const QString& usage) {
    const std::vector<ListedOption> options = listedOptions(parser);
    QStringList columns;
    qsizetype width = 0;
    for (const ListedOption& option : options) {
        QStringList names;
        for (const QString& name : option.names)
            names << dashed(name);
        QString column = names.join(QStringLiteral(", "));
        if (!option.valueName.isEmpty())
            column += " <" + option.valueName + '>';
        width = std::max(width, column.size());
        columns << column;
    }
    QString text = "usage: geocover-cli " + completeUsage(parser, usage) + "\n";
    if (!options.empty())
        text += QStringLiteral("options:\n");
    for (std::size_t k = 0; k < options.size(); ++k) {
        const ListedOption& option = options[k];
        text += "  " + columns[qsizetype(k)].leftJustified(width + 2) + option.description;
        // Before parsing anything but --help, value() is the option's default.
        const QString defaultValue =
            option.valueName.isEmpty() ? QString() : parser.value(option.names.last());
        if (!defaultValue.isEmpty())
            text += " (default: " + defaultValue + ')';
        text += '\n';
    }
    return text;
}

void showHelp(const QString& text) {
    const QByteArray bytes = text.toLocal8Bit();
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout);
    std::fflush(stdout);
    throw HelpShown();
}

void parseOrThrow(QCommandLineParser& parser, const QStringList& arguments, int positionalCount,
                  const QString& usage) {
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    addHelpOption(parser);
    // parse() takes the first element as the program name; keep the command name positional.
    const bool parsed = parser.parse(QStringList{QStringLiteral("geocover-cli")} + arguments);
    if (parser.isSet(kHelpName))
        showHelp(helpText(parser, usage));
    if (!parsed)
        throw UsageError(parser.errorText() + "\nusage: " + completeUsage(parser, usage));
    if (positionalCount >= 0 && parser.positionalArguments().size() != positionalCount)
        throw UsageError("expected " + QString::number(positionalCount) +
                         " argument(s), got " +
                         QString::number(parser.positionalArguments().size()) +
                         "\nusage: " + completeUsage(parser, usage));
}

double parseNumber(const QString& text, const QString& option) {
    bool ok = false;
    const double value = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value))
        throw InputError(("--" + option + ": '" + text + "' is not a finite number").toStdString());
    return value;
}

geometry::Vec3 parseVec3(const QString& text, const QString& option) {
    const QStringList parts = text.split(',');
    if (parts.size() != 3)
        throw InputError(("--" + option + ": expected X,Y,Z, got '" + text + "'").toStdString());
    return {parseNumber(parts[0], option), parseNumber(parts[1], option),
            parseNumber(parts[2], option)};
}

QJsonArray toJson(const geometry::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

void printJson(const QJsonObject& object) {
    const QByteArray text = QJsonDocument(object).toJson(QJsonDocument::Indented);
    std::fwrite(text.constData(), 1, static_cast<std::size_t>(text.size()), stdout);
    std::fflush(stdout);
}

void printJson(const QJsonArray& array) {
    const QByteArray text = QJsonDocument(array).toJson(QJsonDocument::Indented);
    std::fwrite(text.constData(), 1, static_cast<std::size_t>(text.size()), stdout);
    std::fflush(stdout);
}

void printMessage(const QString& message) {
    std::fprintf(stderr, "geocover-cli: %s\n", message.toLocal8Bit().constData());
}

LoadedPanel loadPanel(CliContext& context, const QString& path, const QString& units) {
    host::PanelImportOptions options;
    options.units = io::parseLengthUnit(units.toStdString());
    host::PanelImportResult imported = host::importPanel(path, context.plugins(), options);
    LoadedPanel panel;
    panel.cleanup = imported.cleanup;
    panel.format = imported.format;
    panel.units = imported.unitsFromFile ? QStringLiteral("mm (from file)") : units;
    panel.warnings = imported.warnings;
    for (const QString& warning : panel.warnings)
        printMessage("warning: " + warning);
    panel.mesh = std::make_unique<geometry::PanelMesh>(std::move(imported.mesh));
    return panel;
}

} // namespace geocover::cli
