#pragma once

#include "widgets/preferences.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace geocover::gui {

/// Edit › Preferences: language (each named in its own language; applies after a restart),
/// autosave interval, automatic preview and the preview line length.
class PreferencesDialog : public QDialog {
    Q_OBJECT

public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

    /// What the dialog shows now.
    Preferences preferences() const;
    void setPreferences(const Preferences& preferences);

private:
    QComboBox* m_language;
    QSpinBox* m_autosave;
    QCheckBox* m_autoPreview;
    QDoubleSpinBox* m_lineLength;
    QCheckBox* m_paperYellow;
    QLineEdit* m_robotsFolder;
};

} // namespace geocover::gui
