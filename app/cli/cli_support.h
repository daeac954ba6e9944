#pragma once

#include "geometry/mesh.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <stdexcept>

namespace geocover::host {
class PluginManager;
}

namespace geocover::cli {

/// Exit statuses of geocover-cli (README, "The command line").
enum ExitStatus : int { kExitOk = 0, kExitUsage = 1, kExitBadInput = 2 };

/// A wrong command line: printed with a hint to --help, exit status 1.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

/// `COMMAND --help` was asked for and its text printed on stdout: main exits 0.
class HelpShown : public std::exception {
public:
    const char* what() const noexcept override { return "help shown"; }
};

/// What every command gets: its arguments and the plugins (discovered on first use, so a
/// command that needs none pays nothing for them).
class CliContext {
public:
    explicit CliContext(QStringList arguments);
    ~CliContext();

    const QStringList& arguments() const { return m_arguments; }
    const host::PluginManager& plugins();

private:
    QStringList m_arguments;
    std::unique_ptr<host::PluginManager> m_plugins;
};

/// Parses the command's arguments (arguments[0] is the command name); throws UsageError. Adds
/// -h/--help to every command: with it, prints helpText() and throws HelpShown.
void parseOrThrow(QCommandLineParser& parser, const QStringList& arguments,
                  int positionalCount, const QString& usage);

/// `usage` ("plan MESH --start X,Y,Z [...]") with every option of the parser it does not name
/// appended, so the line can never miss one.
QString completeUsage(const QCommandLineParser& parser, const QString& usage);
/// What `COMMAND --help` prints: the complete usage line, then every option with its value,
/// description and default, all read from the parser itself.
QString helpText(const QCommandLineParser& parser, const QString& usage);
/// Prints `text` as the command's help on stdout and throws HelpShown (for commands that
/// dispatch to sub-commands before any parser exists).
[[noreturn]] void showHelp(const QString& text);

/// "X,Y,Z" -> vector; throws InputError naming the option.
geometry::Vec3 parseVec3(const QString& text, const QString& option);
/// A finite number; throws InputError naming the option.
double parseNumber(const QString& text, const QString& option);

QJsonArray toJson(const geometry::Vec3& v);
void printJson(const QJsonObject& object);
void printJson(const QJsonArray& array);
/// A line on stderr, prefixed with the program name.
void printMessage(const QString& message);

/// A panel loaded for a command: cleaned, with derived data, and what the import reported.
struct LoadedPanel {
    std::unique_ptr<geometry::PanelMesh> mesh;
    geometry::CleanupReport cleanup;
    QString format;
    QString units;
    QStringList warnings;
};

/// Imports MESH (any importable file) with --units for unit-less formats; warnings go to stderr.
LoadedPanel loadPanel(CliContext& context, const QString& path, const QString& units);

} // namespace geocover::cli
