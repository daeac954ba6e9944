#pragma once

// Drives the real main window in tests: prompts answered from queues instead of dialogs, the
// settings in Qt's test location, a sample panel written as a real STL file.

#include "geometry/mesh_cleanup.h"
#include "gui/main_window.h"
#include "io/stl_writer.h"
#include "samples/samples.h"

#include <QQueue>
#include <QStandardPaths>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

namespace geocover::gui::test {

/// What the window asked, and the answers it gets next.
struct ScriptedPrompts {
    QQueue<QString> files;
    QQueue<QMessageBox::StandardButton> answers;
    QStringList errors;
    QStringList questions;
    QQueue<int> choices; ///< answers to choose(): an index, or -1 for Cancel

    UserPrompts prompts() {
        UserPrompts p;
        p.chooseFile = [this](QWidget*, const UserPrompts::FileRequest&) {
            return files.isEmpty() ? QString() : files.dequeue();
        };
        p.ask = [this](QWidget*, const QString&, const QString& text,
                       QMessageBox::StandardButtons) {
            questions << text;
            return answers.isEmpty() ? QMessageBox::Cancel : answers.dequeue();
        };
        p.showError = [this](QWidget*, const QString&, const QString& text) { errors << text; };
        p.choose = [this](QWidget*, const QString&, const QString& text, const QStringList&) {
            questions << text;
            return choices.isEmpty() ? -1 : choices.dequeue();
        };
        return p;
    }
};

/// Settings and autosave files of the tests stay out of the user's.
inline void isolateSettings() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

/// A sample panel as a binary STL in `dir`; returns its path.
inline QString writeSampleStl(const QTemporaryDir& dir, const std::string& name) {
    geometry::TriangleMesh mesh = samples::makeSample(name);
    const QString path = dir.filePath(QString::fromStdString(name) + ".stl");
    io::writeStlBinary(mesh, path.toStdString());
    return path;
}

} // namespace geocover::gui::test
