// geocover-cli: the headless front end of GeoCover (README, "The command line"). JSON on stdout;
// messages and progress on stderr; exit 0 on success, 1 for a wrong command line, 2 for bad input.

#include "cli_support.h"
#include "command_table.h"
#include "geometry/error.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <oneapi/tbb/global_control.h>

namespace {

using namespace geocover::cli;

void printUsage(std::FILE* stream) {
    std::fprintf(stream, "usage: geocover-cli --version | --help | COMMAND [OPTIONS]\ncommands:\n");
    for (const Command& command : commands())
        std::fprintf(stream, "  geocover-cli %s\n", command.usage);
}

const Command* findCommand(const QString& name) {
    for (const Command& command : commands())
        if (name == QLatin1String(command.name))
            return &command;
    return nullptr;
}

// The report lays out text and draws pictures, which needs fonts and so a QGuiApplication; it
// never needs a display, so it runs on the offscreen platform unless another one is asked for.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "report") == 0) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        return std::make_unique<QGuiApplication>(argc, argv);
    }
    return std::make_unique<QCoreApplication>(argc, argv);
}

// The command line itself: the application, the command, its messages and exit status.
int runCommandLine(int argc, char** argv) {
    const std::unique_ptr<QCoreApplication> app = makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("geocover-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(GEOCOVER_VERSION));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.isEmpty()) {
        printUsage(stderr);
        return kExitUsage;
    }
    const QString first = arguments.first();
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        std::printf("geocover-cli %s\n", GEOCOVER_VERSION);
        return kExitOk;
    }
    if (first == QLatin1String("--help") || first == QLatin1String("-h") ||
        first == QLatin1String("help")) {
        printUsage(stdout);
        return kExitOk;
    }
    const Command* command = findCommand(first);
    if (!command) {
        printMessage("unknown command '" + first + "'");
        printUsage(stderr);
        return kExitUsage;
    }
    CliContext context(arguments);
    try {
        return command->run(context);
    } catch (const HelpShown&) {
        return kExitOk;
    } catch (const UsageError& error) {
        printMessage(QString::fromStdString(error.what()));
        return kExitUsage;
    } catch (const geocover::InputError& error) {
        printMessage(QString::fromStdString(error.what()));
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        printMessage("out of memory (the input is too large for this machine)");
        return kExitBadInput;
    } catch (const std::exception& error) {
        printMessage(QStringLiteral("internal error: ") + QString::fromStdString(error.what()));
        return kExitBadInput;
    }
}

} // namespace

int main(int argc, char** argv) {
    // A reference to TBB's scheduler, so that its worker threads can be joined at the end. Left
    // to themselves they are still winding down while the process exits, and LeakSanitizer's
    // exit-time check, which stops every thread to scan its stack, has crashed on one of them.
    tbb::task_scheduler_handle tbbWorkers{tbb::attach{}};
    const int status = runCommandLine(argc, argv);
    // Safe only here: the command is done and the application gone (~QCoreApplication waits
    // for Qt's thread pool), so nothing runs TBB work any more. Joining fails harmlessly (false)
    // when a library still holds a task arena or a global_control; the exit goes on as before.
    tbb::finalize(tbbWorkers, std::nothrow);
    return status;
}
