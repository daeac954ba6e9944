#include "parameter_form.h"

#include "geometry/error.h"
#include "tolerant_spin_box.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace geocover::gui {

namespace {

using Spec = pluginapi::ParameterSpec;
using Type = Spec::Type;

/// Unbounded doubles still need a spin box range; beyond this nobody types panel values.
constexpr double kUnboundedDouble = 1e12;
constexpr int kMaxDecimals = 6;
const char* const kInvalidProperty = "invalid";

QString readableKey(const QString& key) {
    QString text = key;
    text.replace(QLatin1Char('_'), QLatin1Char(' '));
    if (!text.isEmpty())
        text[0] = text[0].toUpper();
    return text;
}

QString unitSuffix(const QString& unit) {
    if (unit.isEmpty())
        return {};
    if (unit == QLatin1String("deg"))
        return QStringLiteral("°");
    return QLatin1Char(' ') + unit;
}

/// Fewest decimals (up to kMaxDecimals) that show x exactly.
int decimalsOf(double x) {
    for (int d = 0; d < kMaxDecimals; ++d) {
        const double scaled = x * std::pow(10.0, d);
        if (std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, std::abs(scaled)))
            return d;
    }
    return kMaxDecimals;
}

/// About a hundredth of the range, as a power of ten: ten wheel clicks cross a tenth of it.
double stepFor(const Spec& spec) {
    if (!spec.minimum || !spec.maximum || *spec.maximum <= *spec.minimum)
        return 1.0;
    return std::pow(10.0, std::floor(std::log10((*spec.maximum - *spec.minimum) / 100.0)));
}

int clampToInt(double value) {
    return static_cast<int>(std::clamp(value, double(std::numeric_limits<int>::min()),
                                       double(std::numeric_limits<int>::max())));
}

TolerantDoubleSpinBox* makeDoubleEditor(const Spec& spec, double value, QWidget* parent) {
    auto* box = new TolerantDoubleSpinBox(parent);
    const double step = stepFor(spec);
    // One decimal finer than the step, and enough to show the default and the value exactly.
    const int decimals =
        std::min(kMaxDecimals, std::max({decimalsOf(step) + 1, decimalsOf(value),
                                         decimalsOf(spec.defaultValue.toDouble())}));
    box->setDecimals(decimals);
    box->setRange(spec.minimum.value_or(-kUnboundedDouble),
                  spec.maximum.value_or(kUnboundedDouble));
    box->setSingleStep(step);
    box->setSuffix(unitSuffix(spec.unit));
    return box;
}

TolerantIntSpinBox* makeIntEditor(const Spec& spec, QWidget* parent) {
    auto* box = new TolerantIntSpinBox(parent);
    box->setRange(clampToInt(spec.minimum.value_or(std::numeric_limits<int>::min())),
                  clampToInt(spec.maximum.value_or(std::numeric_limits<int>::max())));
    box->setSuffix(unitSuffix(spec.unit));
    return box;
}

QComboBox* makeChoiceEditor(const Spec& spec, QWidget* parent) {
    auto* box = new QComboBox(parent);
    for (const QString& choice : spec.choices)
        box->addItem(choice, choice);
    return box;
}

/// What the user typed, as the number it reads as in the editor's locale or in C notation
/// (as on the command line), else as the text itself, for validateParameters to judge.
QVariant typedValue(const QString& text, const QLocale& locale) {
    bool ok = false;
    double number = locale.toDouble(text, &ok);
    if (!ok)
        number = text.trimmed().toDouble(&ok);
    return ok ? QVariant(number) : QVariant(text);
}

QLineEdit* textField(QWidget* editor) {
    if (auto* box = dynamic_cast<TolerantDoubleSpinBox*>(editor))
        return box->editField();
    if (auto* box = dynamic_cast<TolerantIntSpinBox*>(editor))
        return box->editField();
    return qobject_cast<QLineEdit*>(editor);
}

/// Cuts an editor loose from the form: no more signals or rejection calls reach it.
void detach(QWidget* editor, QObject* form) {
    editor->disconnect(form);
    if (auto* box = dynamic_cast<TolerantDoubleSpinBox*>(editor))
        box->onRejected = nullptr;
    if (auto* box = dynamic_cast<TolerantIntSpinBox*>(editor))
        box->onRejected = nullptr;
}

} // namespace

ParameterForm::ParameterForm(QWidget* parent)
    : QWidget(parent)
    , m_layout(new QFormLayout)
    , m_empty(new QLabel(this))
    , m_errorLabel(new QLabel(this)) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addLayout(m_layout);
    m_layout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_empty->setText(tr("No parameters."));
    m_empty->setEnabled(false);
    outer->addWidget(m_empty);
    m_errorLabel->setObjectName(QStringLiteral("parameterErrors"));
    m_errorLabel->setWordWrap(true);
    m_errorLabel->setTextFormat(Qt::PlainText);
    QPalette palette = m_errorLabel->palette();
    palette.setColor(QPalette::WindowText, QColor(0xc6, 0x28, 0x28));
    m_errorLabel->setPalette(palette);
    m_errorLabel->hide();
    outer->addWidget(m_errorLabel);
    outer->addStretch();
}

ParameterForm::~ParameterForm() {
    // Children outlive this class's part of the object: a focus-out sent while QWidget tears
    // them down must not reach commit() or reject() on destroyed rows.
    for (const Row& row : m_rows)
        detach(row.editor, this);
}

void ParameterForm::setSchema(const pluginapi::ParameterSchema& schema, const QVariantMap& values,
                              const QString& owner) {
    const QVariantMap validated = pluginapi::validateParameters(schema, values, owner);
    clearRows();
    m_schema = schema;
    m_owner = owner;
    m_values = validated;
    m_emitted = validated;
    for (const Spec& spec : m_schema)
        addRow(spec, validated.value(spec.key));
    m_empty->setVisible(m_schema.empty());
    updateErrorLabel();
}

void ParameterForm::setValues(const QVariantMap& values) {
    const QVariantMap validated = pluginapi::validateParameters(m_schema, values, m_owner);
    m_values = validated;
    m_emitted = validated;
    for (Row& row : m_rows) {
        showValue(row, validated.value(row.spec.key));
        setRowError(row, {});
    }
    updateErrorLabel();
}

bool ParameterForm::isValid() const {
    return std::all_of(m_rows.begin(), m_rows.end(),
                       [](const Row& row) { return row.error.isEmpty(); });
}

QString ParameterForm::errorText() const {
    QStringList lines;
    for (const Row& row : m_rows)
        if (!row.error.isEmpty())
            lines << row.error;
    return lines.join(QLatin1Char('\n'));
}

QWidget* ParameterForm::editor(const QString& key) const {
    for (const Row& row : m_rows)
        if (row.spec.key == key)
            return row.editor;
    return nullptr;
}

void ParameterForm::clearRows() {
    for (const Row& row : m_rows)
        detach(row.editor, this);
    m_rows.clear();
    // deleteLater: this may run from a slot connected to valuesEdited, i.e. inside a signal
    // or event handler of one of these very editors.
    while (m_layout->rowCount() > 0) {
        const QFormLayout::TakeRowResult taken = m_layout->takeRow(0);
        for (QLayoutItem* item : {taken.labelItem, taken.fieldItem}) {
            if (!item)
                continue;
            if (QWidget* widget = item->widget()) {
                widget->setObjectName(QString()); // findChild(key) must find the new editor
                widget->hide();
                widget->deleteLater();
            }
            delete item;
        }
    }
}

void ParameterForm::addRow(const Spec& spec, const QVariant& value) {
    const std::size_t index = m_rows.size();
    m_rows.push_back(Row{spec, nullptr, {}});
    QWidget* editor = makeEditor(index, value);
    editor->setObjectName(spec.key);
    editor->setToolTip(spec.description);
    m_rows[index].editor = editor;
    showValue(m_rows[index], value);
    auto* label = new QLabel(readableKey(spec.key), this);
    label->setToolTip(spec.description);
    label->setBuddy(editor);
    m_layout->addRow(label, editor);
}

QWidget* ParameterForm::makeEditor(std::size_t row, const QVariant& value) {
    const Spec& spec = m_rows[row].spec;
    switch (spec.type) {
    case Type::Double: {
        auto* box = makeDoubleEditor(spec, value.toDouble(), this);
        // Not on every keystroke: valueChanged then fires only for committed values (Enter,
        // focus out, arrows, wheel).
        box->setKeyboardTracking(false);
        box->onRejected = [this, row] { reject(row); };
        connect(box, &QDoubleSpinBox::editingFinished, this, [this, row] { commit(row); });
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, row] { commit(row); });
        return box;
    }
    case Type::Int: {
        auto* box = makeIntEditor(spec, this);
        box->setKeyboardTracking(false);
        box->onRejected = [this, row] { reject(row); };
        connect(box, &QSpinBox::editingFinished, this, [this, row] { commit(row); });
        connect(box, &QSpinBox::valueChanged, this, [this, row] { commit(row); });
        return box;
    }
    case Type::Bool: {
        auto* box = new QCheckBox(this);
        connect(box, &QCheckBox::toggled, this, [this, row] { commit(row); });
        return box;
    }
    case Type::String: {
        auto* edit = new QLineEdit(this);
        connect(edit, &QLineEdit::editingFinished, this, [this, row] { commit(row); });
        return edit;
    }
    case Type::Choice: {
        auto* box = makeChoiceEditor(spec, this);
        connect(box, &QComboBox::currentIndexChanged, this, [this, row] { commit(row); });
        return box;
    }
    }
    return new QWidget(this);
}

void ParameterForm::showValue(const Row& row, const QVariant& value) {
    const QSignalBlocker block(row.editor);
    switch (row.spec.type) {
    case Type::Double:
        static_cast<QDoubleSpinBox*>(row.editor)->setValue(value.toDouble());
        break;
    case Type::Int:
        static_cast<QSpinBox*>(row.editor)->setValue(value.toInt());
        break;
    case Type::Bool:
        static_cast<QCheckBox*>(row.editor)->setChecked(value.toBool());
        break;
    case Type::String:
        static_cast<QLineEdit*>(row.editor)->setText(value.toString());
        break;
    case Type::Choice: {
        auto* box = static_cast<QComboBox*>(row.editor);
        box->setCurrentIndex(box->findData(value.toString()));
        break;
    }
    }
}

QVariant ParameterForm::editorValue(const Row& row) const {
    switch (row.spec.type) {
    case Type::Double:
        return static_cast<QDoubleSpinBox*>(row.editor)->value();
    case Type::Int:
        return static_cast<QSpinBox*>(row.editor)->value();
    case Type::Bool:
        return static_cast<QCheckBox*>(row.editor)->isChecked();
    case Type::String:
        return static_cast<QLineEdit*>(row.editor)->text();
    case Type::Choice:
        return static_cast<QComboBox*>(row.editor)->currentData();
    }
    return {};
}

void ParameterForm::commit(std::size_t index) {
    Row& row = m_rows[index];
    if (auto* box = qobject_cast<QAbstractSpinBox*>(row.editor); box && !box->hasAcceptableInput())
        return; // reject() reports it when the user finishes
    QVariantMap next = m_values;
    next.insert(row.spec.key, editorValue(row));
    try {
        next = pluginapi::validateParameters(m_schema, next, m_owner);
    } catch (const InputError& e) {
        // The editors' ranges match the schema, so this is a schema the editor cannot express.
        setRowError(row, QString::fromUtf8(e.what()));
        updateErrorLabel();
        return;
    }
    setRowError(row, {});
    updateErrorLabel();
    m_values = next;
    // Emit once the whole form is valid, with every edit made since the last emission.
    if (isValid() && m_values != m_emitted) {
        m_emitted = m_values;
        emit valuesEdited(m_values);
    }
}

void ParameterForm::reject(std::size_t index) {
    Row& row = m_rows[index];
    QString text;
    if (auto* real = qobject_cast<QDoubleSpinBox*>(row.editor))
        text = real->cleanText();
    else if (auto* whole = qobject_cast<QSpinBox*>(row.editor))
        text = whole->cleanText();
    const QVariant typed = typedValue(text, row.editor->locale());
    QVariant accepted;
    try {
        accepted = pluginapi::validateParameters(m_schema, {{row.spec.key, typed}}, m_owner)
                       .value(row.spec.key);
    } catch (const InputError& e) {
        setRowError(row, QString::fromUtf8(e.what()));
        updateErrorLabel();
        return;
    }
    // A valid number the editor could not take as typed (C notation in a German locale, more
    // decimals than shown, an exponent): take it, rounded the way the editor shows numbers.
    showValue(row, accepted);
    commit(index);
}

void ParameterForm::setRowError(Row& row, const QString& error) {
    row.error = error;
    const bool invalid = !error.isEmpty();
    if (row.editor->property(kInvalidProperty).toBool() == invalid)
        return;
    row.editor->setProperty(kInvalidProperty, invalid);
    if (QLineEdit* field = textField(row.editor))
        field->setStyleSheet(invalid ? QStringLiteral("QLineEdit { background: #ffd6d6; }")
                                     : QString());
    else
        row.editor->setStyleSheet(invalid ? QStringLiteral("border: 1px solid #c62828;")
                                          : QString());
}

void ParameterForm::updateErrorLabel() {
    const QString text = errorText();
    m_errorLabel->setText(text);
    m_errorLabel->setVisible(!text.isEmpty());
}

} // namespace geocover::gui
