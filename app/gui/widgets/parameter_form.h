#pragma once

#include "pluginapi/parameter_schema.h"

#include <QString>
#include <QVariantMap>
#include <QWidget>
#include <vector>

class QFormLayout;
class QLabel;

namespace geocover::gui {

/// A settings form built from a plugin's parameter schema alone (MeshLab-style: no per-plugin
/// code). One row a parameter: label = the key made readable, tooltip = its description, and
/// an editor of the parameter's type whose objectName is the key. Values the editors cannot
/// hold (text that is not a number, a number out of range) are rejected: the editor is marked,
/// the message label names the parameter and the reason, and nothing is emitted until the
/// input is corrected.
class ParameterForm : public QWidget {
    Q_OBJECT

public:
    explicit ParameterForm(QWidget* parent = nullptr);
    ~ParameterForm() override;

    /// Rebuilds the form for `schema` showing `values` (keys not given take their defaults).
    /// `owner` (a plugin id) only makes messages clearer. Throws InputError for values the
    /// schema refuses; the form is then unchanged.
    void setSchema(const pluginapi::ParameterSchema& schema, const QVariantMap& values,
                   const QString& owner = {});
    /// Shows other values in the same form (keys not given take their defaults). Throws
    /// InputError, naming the parameter and the reason, and leaves the form unchanged.
    void setValues(const QVariantMap& values);

    /// The complete, validated values the form shows; while isValid() is false, the last valid
    /// ones (the rejected input is not part of them).
    QVariantMap values() const { return m_values; }
    /// False while an editor holds input that was rejected (or is still incomplete).
    bool isValid() const;
    /// Why the form is invalid, one line per rejected parameter; empty when valid.
    QString errorText() const;

    const pluginapi::ParameterSchema& schema() const { return m_schema; }
    QString owner() const { return m_owner; }
    /// The editor of a parameter (also found by objectName = key); null for an unknown key.
    QWidget* editor(const QString& key) const;

signals:
    /// After the user finished an edit (editing finished, toggled, choice changed) that leaves
    /// the form valid and changes its values: the complete validated set.
    void valuesEdited(const QVariantMap& values);

private:
    struct Row {
        pluginapi::ParameterSpec spec;
        QWidget* editor = nullptr;
        QString error; ///< why the editor's input was rejected; empty when accepted
    };

    void clearRows();
    void addRow(const pluginapi::ParameterSpec& spec, const QVariant& value);
    QWidget* makeEditor(std::size_t row, const QVariant& value);
    void showValue(const Row& row, const QVariant& value);
    /// The row's editor finished an edit: validate it, then emit when the form is valid.
    void commit(std::size_t row);
    /// The row's editor holds input it cannot take: record why in validateParameters' words.
    void reject(std::size_t row);
    QVariant editorValue(const Row& row) const;
    void setRowError(Row& row, const QString& error);
    void updateErrorLabel();

    pluginapi::ParameterSchema m_schema;
    QString m_owner;
    QVariantMap m_values;  ///< the last valid values
    QVariantMap m_emitted; ///< what was last set or emitted
    std::vector<Row> m_rows;
    QFormLayout* m_layout;
    QLabel* m_empty;
    QLabel* m_errorLabel;
};

} // namespace geocover::gui
