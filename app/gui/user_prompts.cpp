#include "gui/user_prompts.h"

#include <QFileDialog>
#include <QPushButton>

namespace geocover::gui {

UserPrompts UserPrompts::dialogs() {
    UserPrompts prompts;
    prompts.chooseFile = [](QWidget* parent, const FileRequest& request) {
        switch (request.mode) {
        case FileMode::Open:
            return QFileDialog::getOpenFileName(parent, request.title, request.suggested,
                                                request.filter);
        case FileMode::Save:
            return QFileDialog::getSaveFileName(parent, request.title, request.suggested,
                                                request.filter);
        case FileMode::Directory:
            return QFileDialog::getExistingDirectory(parent, request.title, request.suggested);
        }
        return QString();
    };
    prompts.ask = [](QWidget* parent, const QString& title, const QString& text,
                     QMessageBox::StandardButtons buttons) {
        return QMessageBox::question(parent, title, text, buttons);
    };
    prompts.showError = [](QWidget* parent, const QString& title, const QString& text) {
        QMessageBox::warning(parent, title, text);
    };
    prompts.choose = [](QWidget* parent, const QString& title, const QString& text,
                        const QStringList& choices) {
        QMessageBox box(QMessageBox::Question, title, text, QMessageBox::Cancel, parent);
        QList<QAbstractButton*> buttons;
        for (const QString& choice : choices)
            buttons << box.addButton(choice, QMessageBox::AcceptRole);
        if (!buttons.isEmpty())
            box.setDefaultButton(qobject_cast<QPushButton*>(buttons.front()));
        box.exec();
        return static_cast<int>(buttons.indexOf(box.clickedButton()));
    };
    return prompts;
}

} // namespace geocover::gui
