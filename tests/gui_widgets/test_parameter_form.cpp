// ParameterForm built from the real criterion plugins' schemas and from a hand-made schema with
// every parameter type: the editors, their ranges and defaults, emission after finished edits
// only, and rejection (with the parameter named) of input the schema refuses.

#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "pluginapi/criterion_plugin.h"
#include "widgets/parameter_form.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

using namespace geocover;
using gui::ParameterForm;
using pluginapi::ParameterSchema;

namespace {

ParameterSchema everyType() {
    using namespace pluginapi::param;
    ParameterSchema schema{number("stand_off", 300.0, 10.0, 1000.0, "mm", QStringLiteral("d0")),
                           whole("passes", 4, 1, 20, QStringLiteral("how many")),
                           flag("closed_loop", false, QStringLiteral("return to start")),
                           text("label", QStringLiteral("cell A"), QStringLiteral("a name")),
                           choice("mode", {QStringLiteral("fast"), QStringLiteral("exact")},
                                  QStringLiteral("speed or accuracy"))};
    pluginapi::ParameterSpec free;
    free.key = QStringLiteral("offset");
    free.type = pluginapi::ParameterSpec::Type::Double;
    free.defaultValue = -2.5;
    schema.push_back(free);
    return schema;
}

/// Replaces the editor's whole text by typing, the way a user would.
void retype(QWidget* editor, const QString& text) {
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(editor, Qt::Key_Delete);
    QTest::keyClicks(editor, text);
}

/// The editor's text without prefix and suffix (the unit stays when the number is retyped).
QString editText(QWidget* editor) {
    if (auto* real = qobject_cast<QDoubleSpinBox*>(editor))
        return real->cleanText();
    if (auto* whole = qobject_cast<QSpinBox*>(editor))
        return whole->cleanText();
    return qobject_cast<QLineEdit*>(editor)->text();
}

} // namespace

class TestParameterForm : public QObject {
    Q_OBJECT

    std::unique_ptr<host::PluginManager> m_plugins;

private slots:
    void initTestCase() {
        m_plugins = std::make_unique<host::PluginManager>(
            QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")});
        m_plugins->discover();
    }

    void criterionPluginSchemas() {
        int checked = 0;
        for (const auto& [record, plugin] : m_plugins->instancesOf<pluginapi::CriterionPlugin>()) {
            const ParameterSchema schema = plugin->parameters();
            ParameterForm form;
            form.setSchema(schema, {}, record->meta.id);
            QCOMPARE(form.values(), pluginapi::withDefaults(schema));
            QVERIFY(form.isValid());
            for (const pluginapi::ParameterSpec& spec : schema) {
                QCOMPARE(spec.type, pluginapi::ParameterSpec::Type::Double);
                auto* box = form.findChild<QDoubleSpinBox*>(spec.key);
                QVERIFY2(box, qPrintable(spec.key));
                QCOMPARE(form.editor(spec.key), box);
                QCOMPARE(box->minimum(), *spec.minimum);
                QCOMPARE(box->maximum(), *spec.maximum);
                QCOMPARE(box->value(), spec.defaultValue.toDouble());
                QCOMPARE(box->toolTip(), spec.description);
                QVERIFY(box->singleStep() > 0.0 && box->singleStep() <= *spec.maximum / 10.0);
                // The label is the key made readable, with the description as tooltip.
                QString readable = spec.key;
                readable.replace(QLatin1Char('_'), QLatin1Char(' '));
                bool labelled = false;
                for (const QLabel* label : form.findChildren<QLabel*>())
                    if (label->buddy() == box) {
                        QCOMPARE(label->text().toLower(), readable);
                        QCOMPARE(label->toolTip(), spec.description);
                        labelled = true;
                    }
                QVERIFY(labelled);
            }
            ++checked;
        }
        QCOMPARE(checked, 2); // indirect and direct
        const host::PluginRecord* indirect = m_plugins->find(u"indirect");
        QVERIFY(indirect && indirect->instance);
        ParameterForm form;
        form.setSchema(qobject_cast<pluginapi::CriterionPlugin*>(indirect->instance)->parameters(),
                       {{"theta_n", 45}}, QStringLiteral("indirect"));
        auto* theta = form.findChild<QDoubleSpinBox*>(QStringLiteral("theta_n"));
        QVERIFY(theta);
        QCOMPARE(theta->suffix(), QStringLiteral("°")); // unit "deg"
        QCOMPARE(theta->value(), 45.0);
        QCOMPARE(form.values().value("theta_n").typeId(), QMetaType::Double); // converted
    }

    void everyTypeGetsItsEditor() {
        ParameterForm form;
        form.setSchema(everyType(), {{"passes", 7}}, QStringLiteral("test"));
        auto* standOff = form.findChild<QDoubleSpinBox*>(QStringLiteral("stand_off"));
        QVERIFY(standOff);
        QCOMPARE(standOff->minimum(), 10.0);
        QCOMPARE(standOff->maximum(), 1000.0);
        QCOMPARE(standOff->value(), 300.0);
        QCOMPARE(standOff->suffix(), QStringLiteral(" mm"));
        QCOMPARE(standOff->singleStep(), 1.0); // a hundredth of 990, as a power of ten
        auto* passes = form.findChild<QSpinBox*>(QStringLiteral("passes"));
        QVERIFY(passes);
        QCOMPARE(passes->minimum(), 1);
        QCOMPARE(passes->maximum(), 20);
        QCOMPARE(passes->value(), 7); // given, not the default
        auto* closed = form.findChild<QCheckBox*>(QStringLiteral("closed_loop"));
        QVERIFY(closed);
        QVERIFY(!closed->isChecked());
        auto* label = form.findChild<QLineEdit*>(QStringLiteral("label"));
        QVERIFY(label);
        QCOMPARE(label->text(), QStringLiteral("cell A"));
        auto* mode = form.findChild<QComboBox*>(QStringLiteral("mode"));
        QVERIFY(mode);
        QCOMPARE(mode->count(), 2);
        QCOMPARE(mode->currentText(), QStringLiteral("fast"));
        auto* offset = form.findChild<QDoubleSpinBox*>(QStringLiteral("offset"));
        QVERIFY(offset);
        QCOMPARE(offset->value(), -2.5);
        QVERIFY(offset->minimum() < -1e6 && offset->maximum() > 1e6); // unbounded
        const QVariantMap values = form.values();
        QCOMPARE(values.size(), 6);
        QCOMPARE(values.value("passes"), QVariant(7));
        QCOMPARE(values.value("mode"), QVariant(QStringLiteral("fast")));
    }

    void finishedEditsEmitCompleteValues() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        QWidget* standOff = form.editor(QStringLiteral("stand_off"));
        retype(standOff, QStringLiteral("450"));
        QCOMPARE(edited.count(), 0); // typing alone does not emit
        QTest::keyClick(standOff, Qt::Key_Return);
        QCOMPARE(edited.count(), 1);
        QVariantMap values = edited.takeFirst().front().toMap();
        QCOMPARE(values.size(), 6);
        QCOMPARE(values.value("stand_off").toDouble(), 450.0);
        QCOMPARE(values.value("passes").toInt(), 4);
        QCOMPARE(form.values(), values);

        QTest::keyClick(standOff, Qt::Key_Return); // same value again: nothing new
        QCOMPARE(edited.count(), 0);

        static_cast<QCheckBox*>(form.editor(QStringLiteral("closed_loop")))->click();
        QCOMPARE(edited.count(), 1);
        QCOMPARE(edited.takeFirst().front().toMap().value("closed_loop"), QVariant(true));

        static_cast<QComboBox*>(form.editor(QStringLiteral("mode")))->setCurrentIndex(1);
        QCOMPARE(edited.count(), 1);
        QCOMPARE(edited.takeFirst().front().toMap().value("mode"),
                 QVariant(QStringLiteral("exact")));

        QWidget* label = form.editor(QStringLiteral("label"));
        retype(label, QStringLiteral("cell B"));
        QCOMPARE(edited.count(), 0);
        QTest::keyClick(label, Qt::Key_Return);
        QCOMPARE(edited.count(), 1);
        QCOMPARE(edited.takeFirst().front().toMap().value("label"),
                 QVariant(QStringLiteral("cell B")));

        // The spin box's arrow keys commit a step at once.
        QTest::keyClick(form.editor(QStringLiteral("passes")), Qt::Key_Up);
        QCOMPARE(edited.count(), 1);
        QCOMPARE(edited.takeFirst().front().toMap().value("passes"), QVariant(5));
    }

    void notANumberIsRejectedAndNamed() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        QWidget* standOff = form.editor(QStringLiteral("stand_off"));
        retype(standOff, QStringLiteral("abc"));
        QTest::keyClick(standOff, Qt::Key_Return);
        QCOMPARE(edited.count(), 0);
        QVERIFY(!form.isValid());
        QVERIFY2(form.errorText().contains(QLatin1String("'stand_off'")),
                 qPrintable(form.errorText()));
        QVERIFY2(form.errorText().contains(QLatin1String("not a number")),
                 qPrintable(form.errorText()));
        QCOMPARE(editText(standOff), QStringLiteral("abc")); // kept for correction
        QVERIFY(standOff->property("invalid").toBool());
        auto* message = form.findChild<QLabel*>(QStringLiteral("parameterErrors"));
        QVERIFY(message && !message->isHidden());
        QCOMPARE(message->text(), form.errorText());
        QCOMPARE(form.values().value("stand_off").toDouble(), 300.0); // the last valid value

        // Another valid edit meanwhile is kept but not emitted: the form as a whole is invalid.
        static_cast<QCheckBox*>(form.editor(QStringLiteral("closed_loop")))->click();
        QCOMPARE(edited.count(), 0);

        retype(standOff, QStringLiteral("250"));
        QTest::keyClick(standOff, Qt::Key_Return);
        QVERIFY(form.isValid());
        QVERIFY(form.errorText().isEmpty());
        QVERIFY(message->isHidden());
        QVERIFY(!standOff->property("invalid").toBool());
        QCOMPARE(edited.count(), 1);
        const QVariantMap values = edited.takeFirst().front().toMap();
        QCOMPARE(values.value("stand_off").toDouble(), 250.0);
        QCOMPARE(values.value("closed_loop"), QVariant(true));
    }

    void outOfRangeIsRejectedInTheSchemasWords() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        QWidget* standOff = form.editor(QStringLiteral("stand_off"));
        retype(standOff, QStringLiteral("5000"));
        QTest::keyClick(standOff, Qt::Key_Enter);
        QCOMPARE(edited.count(), 0);
        QVERIFY(!form.isValid());
        // validateParameters' own wording.
        QString expected;
        try {
            pluginapi::validateParameters(everyType(), {{"stand_off", 5000.0}},
                                          QStringLiteral("test"));
        } catch (const InputError& e) {
            expected = QString::fromUtf8(e.what());
        }
        QVERIFY(expected.contains(QLatin1String("out of range")));
        QCOMPARE(form.errorText(), expected);
        QCOMPARE(static_cast<QDoubleSpinBox*>(standOff)->value(), 300.0);

        QWidget* passes = form.editor(QStringLiteral("passes"));
        retype(passes, QStringLiteral("2.5"));
        QTest::keyClick(passes, Qt::Key_Return);
        QCOMPARE(form.errorText().split(QLatin1Char('\n')).size(), 2); // both named, one a line
        QVERIFY(form.errorText().contains(QLatin1String("'passes'")));
        QVERIFY(form.errorText().contains(QLatin1String("whole number")));
        QCOMPARE(edited.count(), 0);
    }

    void leavingAnInvalidEditorRejectsIt() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        form.show();
        QVERIFY(QTest::qWaitForWindowExposed(&form));
        form.activateWindow();
        QWidget* passes = form.editor(QStringLiteral("passes"));
        passes->setFocus();
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        retype(passes, QStringLiteral("99"));
        QVERIFY(form.isValid()); // not finished yet
        form.editor(QStringLiteral("label"))->setFocus();
        QVERIFY(!form.isValid());
        QVERIFY(form.errorText().contains(QLatin1String("'passes'")));
        QCOMPARE(editText(passes), QStringLiteral("99"));
        QCOMPARE(edited.count(), 0);
    }

    void validTextTheEditorCannotShowIsTaken() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        QWidget* standOff = form.editor(QStringLiteral("stand_off"));
        retype(standOff, QStringLiteral("1e2")); // C notation, as on the command line
        QTest::keyClick(standOff, Qt::Key_Return);
        QVERIFY2(form.isValid(), qPrintable(form.errorText()));
        QCOMPARE(edited.count(), 1);
        QCOMPARE(form.values().value("stand_off").toDouble(), 100.0);
    }

    void setValuesValidatesFirst() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QSignalSpy edited(&form, &ParameterForm::valuesEdited);
        form.setValues({{"stand_off", 120.0}, {"mode", "EXACT"}, {"closed_loop", "true"}});
        QCOMPARE(edited.count(), 0); // programmatic: no emission
        QCOMPARE(static_cast<QDoubleSpinBox*>(form.editor("stand_off"))->value(), 120.0);
        QCOMPARE(static_cast<QComboBox*>(form.editor("mode"))->currentText(),
                 QStringLiteral("exact"));
        QVERIFY(static_cast<QCheckBox*>(form.editor("closed_loop"))->isChecked());
        QCOMPARE(form.values().value("passes"), QVariant(4)); // not given: default
        const QVariantMap before = form.values();

        for (const QVariantMap& bad :
             {QVariantMap{{"stand_off", 5.0}}, QVariantMap{{"passes", "many"}},
              QVariantMap{{"mode", "slow"}}, QVariantMap{{"speed", 1.0}}}) {
            const QString key = bad.firstKey();
            try {
                form.setValues(bad);
                QFAIL("setValues accepted a bad value");
            } catch (const InputError& e) {
                QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1Char('\'') + key +
                                                              QLatin1Char('\'')),
                         e.what());
            }
            QCOMPARE(form.values(), before);
            QCOMPARE(static_cast<QDoubleSpinBox*>(form.editor("stand_off"))->value(), 120.0);
        }
        QVERIFY_THROWS_EXCEPTION(InputError, form.setSchema(everyType(), {{"passes", 0}}));
        QCOMPARE(form.values(), before);
    }

    void setValuesClearsARejection() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        QWidget* standOff = form.editor(QStringLiteral("stand_off"));
        retype(standOff, QStringLiteral("x"));
        QTest::keyClick(standOff, Qt::Key_Return);
        QVERIFY(!form.isValid());
        form.setValues({{"stand_off", 310.0}});
        QVERIFY(form.isValid());
        QCOMPARE(static_cast<QDoubleSpinBox*>(standOff)->value(), 310.0);
        QVERIFY(!editText(standOff).contains(QLatin1Char('x')));
    }

    void newSchemaReplacesTheEditors() {
        ParameterForm form;
        form.setSchema(everyType(), {}, QStringLiteral("test"));
        form.setSchema({pluginapi::param::flag("only", true, QStringLiteral("one"))}, {},
                       QStringLiteral("other"));
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QVERIFY(!form.findChild<QWidget*>(QStringLiteral("stand_off")));
        QVERIFY(form.findChild<QCheckBox*>(QStringLiteral("only")));
        QCOMPARE(form.values(), (QVariantMap{{"only", true}}));
        QCOMPARE(form.owner(), QStringLiteral("other"));

        form.setSchema({}, {}, QStringLiteral("none"));
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QVERIFY(form.values().isEmpty());
        QVERIFY(form.isValid());
        QVERIFY(!form.findChild<QCheckBox*>(QStringLiteral("only")));
    }
};

QTEST_MAIN(TestParameterForm)
#include "test_parameter_form.moc"
