#include "preferences_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

namespace geocover::gui {

PreferencesDialog::PreferencesDialog(QWidget* parent)
    : QDialog(parent)
    , m_language(new QComboBox(this))
    , m_autosave(new QSpinBox(this))
    , m_autoPreview(new QCheckBox(this))
    , m_lineLength(new QDoubleSpinBox(this))
    , m_paperYellow(new QCheckBox(this))
    , m_robotsFolder(new QLineEdit(this)) {
    setWindowTitle(tr("Preferences"));

    m_language->setObjectName(QStringLiteral("language"));
    m_language->addItem(tr("System default"), QString());
    // Each language in its own name, untranslated: a user who cannot read the current
    // language still finds theirs.
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
    m_language->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
    auto* restartNote = new QLabel(tr("A change of language applies after a restart."), this);
    restartNote->setWordWrap(true);
    restartNote->setEnabled(false);

    m_autosave->setObjectName(QStringLiteral("autosaveMinutes"));
    m_autosave->setRange(0, Preferences::kMaxAutosaveMinutes);
    m_autosave->setSpecialValueText(tr("Off"));
    m_autosave->setSuffix(tr(" min"));

    m_autoPreview->setObjectName(QStringLiteral("autoPreview"));
    m_autoPreview->setText(tr("Compute the preview after every change"));

    m_lineLength->setObjectName(QStringLiteral("previewLineLengthMm"));
    m_lineLength->setRange(Preferences::kMinPreviewLineLengthMm,
                           Preferences::kMaxPreviewLineLengthMm);
    m_lineLength->setDecimals(0);
    m_lineLength->setSingleStep(10.0);
    m_lineLength->setSuffix(tr(" mm"));
    m_lineLength->setToolTip(tr("Length of the start direction line drawn on the panel"));

    m_paperYellow->setObjectName(QStringLiteral("paperYellowSets"));
    m_paperYellow->setText(tr("Draw every saved set in the paper's yellow"));
    m_paperYellow->setToolTip(tr("Off: each saved set in its own colour, as in the Project tree"));

    m_robotsFolder->setObjectName(QStringLiteral("robotsFolder"));
    m_robotsFolder->setPlaceholderText(tr("None: the robot library only"));
    m_robotsFolder->setToolTip(tr("A folder of your own robot URDF files, offered in the Robot "
                                  "dock beside the robot library"));

    auto* form = new QFormLayout;
    form->addRow(tr("Language:"), m_language);
    form->addRow(QString(), restartNote);
    form->addRow(tr("Autosave every:"), m_autosave);
    form->addRow(tr("Preview:"), m_autoPreview);
    form->addRow(tr("Start line length:"), m_lineLength);
    form->addRow(tr("Saved sets:"), m_paperYellow);
    form->addRow(tr("Robots folder:"), m_robotsFolder);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch();
    layout->addWidget(buttons);

    setPreferences(Preferences{});
}

Preferences PreferencesDialog::preferences() const {
    Preferences p;
    p.language = m_language->currentData().toString();
    p.autosaveMinutes = m_autosave->value();
    p.autoPreview = m_autoPreview->isChecked();
    p.previewLineLengthMm = m_lineLength->value();
    p.paperYellowSets = m_paperYellow->isChecked();
    p.robotsFolder = m_robotsFolder->text().trimmed();
    return p;
}

void PreferencesDialog::setPreferences(const Preferences& preferences) {
    const int language = m_language->findData(preferences.language);
    m_language->setCurrentIndex(language < 0 ? 0 : language);
    m_autosave->setValue(preferences.autosaveMinutes);
    m_autoPreview->setChecked(preferences.autoPreview);
    m_lineLength->setValue(preferences.previewLineLengthMm);
    m_paperYellow->setChecked(preferences.paperYellowSets);
    m_robotsFolder->setText(preferences.robotsFolder);
}

} // namespace geocover::gui
