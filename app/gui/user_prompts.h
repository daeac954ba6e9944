#pragma once

#include <QMessageBox>
#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace geocover::gui {

/// What the main window asks the user: a file to open or save, a yes/no/cancel question, an
/// error to acknowledge. The defaults show the standard Qt dialogs; tests replace the functions
/// so the real actions run without anyone at the keyboard.
struct UserPrompts {
    enum class FileMode { Open, Save, Directory };
    struct FileRequest {
        FileMode mode = FileMode::Open;
        QString title;
        QString filter;    ///< Qt file dialog filter, e.g. "GeoCover projects (*.cppproj)"
        QString suggested; ///< directory or file to start from
    };
    /// Returns the chosen path, or empty when cancelled.
    std::function<QString(QWidget* parent, const FileRequest&)> chooseFile;
    /// Returns the button pressed.
    std::function<QMessageBox::StandardButton(QWidget* parent, const QString& title,
                                              const QString& text,
                                              QMessageBox::StandardButtons buttons)>
        ask;
    /// Shows an error the user must acknowledge.
    std::function<void(QWidget* parent, const QString& title, const QString& text)> showError;
    /// Offers `choices` (button labels, the first the default) and Cancel; returns the index
    /// chosen, or -1 for Cancel. Unset: every question is cancelled.
    std::function<int(QWidget* parent, const QString& title, const QString& text,
                      const QStringList& choices)>
        choose;

    /// The standard dialogs.
    static UserPrompts dialogs();
};

} // namespace geocover::gui
