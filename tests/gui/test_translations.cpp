// The German and French translations: complete (every message translated, placeholders kept),
// compiled into the program, and usable (menus translated, one accelerator letter per entry in
// each menu).

#include "gui/main_window.h"
#include "gui/translations.h"
#include "gui_fixtures.h"

#include <QApplication>
#include <QFile>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTranslator>
#include <QXmlStreamReader>

using namespace geocover;
using namespace geocover::gui;

namespace {

struct Message {
    QString context, source;
    QStringList translations; ///< one, or one per plural form of a numerus message
    bool unfinished = false;
};

/// The text of a <translation>, or its <numerusform>s.
QStringList readTranslation(QXmlStreamReader& xml) {
    QStringList forms;
    QString text;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
            forms << xml.readElementText();
        else if (xml.isCharacters())
            text += xml.text();
        else if (xml.isEndElement() && xml.name() == QLatin1String("translation"))
            break;
    }
    return forms.isEmpty() ? QStringList{text} : forms;
}

std::vector<Message> readTs(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    QXmlStreamReader xml(&file);
    std::vector<Message> messages;
    QString context;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("name"))
            context = xml.readElementText();
        else if (xml.name() == QLatin1String("message"))
            messages.push_back({context, {}, {}, false});
        else if (xml.name() == QLatin1String("source") && !messages.empty())
            messages.back().source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation") && !messages.empty()) {
            messages.back().unfinished =
                xml.attributes().value("type") == QLatin1String("unfinished");
            messages.back().translations = readTranslation(xml);
        }
    }
    if (xml.hasError())
        qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return messages;
}

QStringList placeholders(const QString& text) {
    QStringList found;
    static const QRegularExpression re(QStringLiteral("%(\\d+|n)"));
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.sort();
    return found;
}

QString tsPath(const char* language) {
    return QStringLiteral(GEOCOVER_SOURCE_DIR "/translations/geocover_%1.ts").arg(language);
}

} // namespace

class TestTranslations : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }

    void everyMessageIsTranslatedWithItsPlaceholders_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("de") << "de";
        QTest::newRow("fr") << "fr";
    }
    void everyMessageIsTranslatedWithItsPlaceholders() {
        QFETCH(QString, language);
        const std::vector<Message> messages = readTs(tsPath(qPrintable(language)));
        QVERIFY(messages.size() > 200);
        QStringList problems;
        for (const Message& m : messages) {
            for (const QString& translation : m.translations) {
                if (m.unfinished || translation.trimmed().isEmpty())
                    problems << QStringLiteral("untranslated: %1 / %2").arg(m.context, m.source);
                else if (placeholders(m.source) != placeholders(translation))
                    problems << QStringLiteral("placeholders differ: %1 → %2")
                                    .arg(m.source, translation);
                else if (m.source.contains('&') && !m.source.contains("&&") &&
                         translation.count('&') != 1)
                    problems << QStringLiteral("accelerator lost: %1 → %2")
                                    .arg(m.source, translation);
            }
        }
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    }

    void menusAreTranslatedWithDistinctAccelerators_data() {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("fileMenu");
        QTest::newRow("en") << "en" << "&File";
        QTest::newRow("de") << "de" << "&Datei";
        QTest::newRow("fr") << "fr" << "&Fichier";
    }
    void menusAreTranslatedWithDistinctAccelerators() {
        QFETCH(QString, language);
        QFETCH(QString, fileMenu);
        QTranslator translator; // English is the source language: no translator
        if (language != QLatin1String("en")) {
            QVERIFY(translator.load(QStringLiteral(":/i18n/geocover_%1.qm").arg(language)));
            QCoreApplication::installTranslator(&translator);
        }
        {
            MainWindow window;
            const QList<QAction*> menus = window.menuBar()->actions();
            QCOMPARE(menus.front()->text(), fileMenu);
            QStringList problems;
            QSet<QChar> topLevel;
            for (QAction* menuAction : menus) {
                const QString title = menuAction->text();
                const int at = title.indexOf('&');
                if (at < 0 || at + 1 >= title.size() || topLevel.contains(title[at + 1].toLower()))
                    problems << QStringLiteral("menu bar: %1").arg(title);
                else
                    topLevel.insert(title[at + 1].toLower());
                QSet<QChar> letters;
                for (QAction* action : menuAction->menu()->actions()) {
                    const QString text = action->text();
                    const int amp = text.indexOf('&');
                    if (action->isSeparator() || amp < 0 || amp + 1 >= text.size())
                        continue;
                    const QChar letter = text[amp + 1].toLower();
                    if (letters.contains(letter))
                        problems << QStringLiteral("%1: '%2' repeats %3").arg(title, text, letter);
                    letters.insert(letter);
                }
            }
            QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
        }
        QCoreApplication::removeTranslator(&translator);
    }

    void systemLanguageSelection() {
        QCOMPARE(installTranslations(*QCoreApplication::instance(), QStringLiteral("en")),
                 QStringLiteral("en"));
        QCOMPARE(QCoreApplication::translate("QObject", "&File"), QStringLiteral("&File"));
    }
};

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"
