// geocover: the workstation (README, "The workstation GUI"; docs/design.md).
#include "document/document.h"
#include "geometry/error.h"
#include "gui/gui_options.h"
#include "gui/main_window.h"
#include "gui/screenshot.h"
#include "gui/translations.h"
#include "widgets/message_log.h"
#include "widgets/preferences_dialog.h"

#include <QApplication>
#include <QIcon>
#include <QSettings>
#include <QTextStream>
#include <cstdio>

namespace {

void printLine(FILE* stream, const QString& text) {
    QTextStream(stream) << text << (text.endsWith('\n') ? "" : "\n");
}

/// For --screenshot: nobody is at the keyboard, so errors go to stderr and fail the run, and
/// every question is answered no.
geocover::gui::UserPrompts headlessPrompts(bool& failed) {
    geocover::gui::UserPrompts prompts;
    prompts.chooseFile = [](QWidget*, const geocover::gui::UserPrompts::FileRequest&) {
        return QString();
    };
    prompts.ask = [](QWidget*, const QString&, const QString&, QMessageBox::StandardButtons) {
        return QMessageBox::No;
    };
    prompts.showError = [&failed](QWidget*, const QString&, const QString& text) {
        printLine(stderr, QStringLiteral("geocover: ") + text);
        failed = true;
    };
    return prompts;
}

} // namespace

int main(int argc, char** argv) {
    // Qt 3D's OpenGL renderer: the RHI default does not draw in every X server
    // (docs/build-notes.md).
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("GeoCover"));
    QApplication::setApplicationName(QStringLiteral("GeoCover"));
    QApplication::setApplicationVersion(QStringLiteral(GEOCOVER_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("io.geocover.GeoCover"));
    // The icon the package installs in the hicolor theme, else the same PNGs compiled in from
    // resources/geocover.qrc (a build tree).
    QIcon builtIn;
    for (const int size : {16, 22, 24, 32, 48, 64, 128, 256})
        builtIn.addFile(QStringLiteral(":/icons/io.geocover.GeoCover-%1.png").arg(size),
                        QSize(size, size));
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("io.geocover.GeoCover"), builtIn));

    geocover::gui::GuiOptions options;
    try {
        options = geocover::gui::parseGuiOptions(QApplication::arguments());
    } catch (const geocover::gui::GuiOptionsHelp& help) {
        printLine(stdout, help.text);
        return 0;
    } catch (const geocover::InputError& e) {
        printLine(stderr, QString::fromStdString(e.what()));
        return 2;
    }
    QSettings settings;
    const QString language = options.language.isEmpty()
                                 ? geocover::gui::Preferences::load(settings).language
                                 : options.language;
    geocover::gui::installTranslations(app, language);

    geocover::gui::MainWindow window;
    // Qt's own warnings (OpenGL, plugins, refused edits) reach the Messages dock too.
    window.messages().installQtMessageHandler();
    bool failed = false;
    if (!options.screenshot.isEmpty())
        window.setPrompts(headlessPrompts(failed));
    if (!options.sample.isEmpty())
        window.openSample(options.sample);
    else if (!options.file.isEmpty())
        window.openPath(options.file);
    window.applyStartOptions(options);

    if (!options.screenshot.isEmpty()) {
        QString warning;
        const QString error = geocover::gui::writeScreenshot(window, options.screenshot, &warning);
        if (!warning.isEmpty())
            printLine(stderr, QStringLiteral("geocover: warning: ") + warning);
        if (!error.isEmpty()) {
            printLine(stderr, QStringLiteral("geocover: ") + error);
            return 1;
        }
        window.document().discardRecoveryFile();
        return failed ? 2 : 0;
    }
    window.show();
    if (options.sample.isEmpty() && options.file.isEmpty())
        window.offerRecovery();
    return QApplication::exec();
}
