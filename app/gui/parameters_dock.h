#pragma once

#include "pluginapi/parameter_schema.h"

#include <QWidget>
#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QSpinBox;

namespace geocover::document {
class Document;
}
namespace geocover::host {
class PluginManager;
}

namespace geocover::gui {

class ParameterForm;

/// The Parameters dock's content: the camera (paper Table 2), the search angle, and the current
/// session's projection factor, start angle and stoppage criterion with a form built from the
/// criterion plugin's parameter schema. Every edit goes through the document's undoable actions;
/// a value the document refuses is put back and reported through problem().
class ParametersPanel : public QWidget {
    Q_OBJECT
public:
    ParametersPanel(document::Document& document, const host::PluginManager& plugins,
                    QWidget* parent = nullptr);

    /// The criterion plugin's schema (empty for an unknown id).
    pluginapi::ParameterSchema criterionSchema(const QString& criterionId) const;
    /// The form of the current session's criterion (tests).
    ParameterForm* criterionForm() const { return m_criterionForm; }

signals:
    void problem(const QString& message);

private:
    QGroupBox* makeCameraGroup();
    QGroupBox* makeSessionGroup();
    void applyCamera();
    void applySession();
    void applyCriterion(const QString& id, const QVariantMap& values);
    void refreshCamera();
    void refreshSession();
    /// Runs a document edit; an InputError becomes problem() and the widgets are refreshed.
    void attempt(const std::function<void()>& edit);

    document::Document& m_document;
    const host::PluginManager& m_plugins;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QDoubleSpinBox* m_vfov = nullptr;
    QDoubleSpinBox* m_standoff = nullptr;
    QDoubleSpinBox* m_searchAngle = nullptr;
    QGroupBox* m_sessionGroup = nullptr;
    QDoubleSpinBox* m_pf = nullptr;
    QDoubleSpinBox* m_angle = nullptr;
    QComboBox* m_criterion = nullptr;
    ParameterForm* m_criterionForm = nullptr;
    QString m_formCriterion; ///< the criterion the form shows now
};

} // namespace geocover::gui
