// The manual page (packaging/deb/geocover-cli.1.in) against the command line: every option the
// overview (`geocover-cli --help`) and the project subcommands' usage lines name appears in it,
// so an option added to a command without a word in the manual is caught here.

#include "support/cli_runner.h"

#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

using namespace geocover::testing;

class TestManPage : public QObject {
    Q_OBJECT

private slots:
    void everyOptionOfTheHelpIsInTheManPage() {
        QFile file(QStringLiteral(GEOCOVER_MAN_PAGE));
        QVERIFY2(file.open(QIODevice::ReadOnly), GEOCOVER_MAN_PAGE);
        // roff writes a literal hyphen as \-.
        const QString man = QString::fromUtf8(file.readAll()).replace(QLatin1String("\\-"), "-");
        const CliRun overview = runCli({"--help"});
        QCOMPARE(overview.status, 0);
        const CliRun project = runCli({"project", "--help"});
        QCOMPARE(project.status, 0);
        const QString help = QString::fromUtf8(overview.out + project.out);
        static const QRegularExpression option(QStringLiteral("--[a-z0-9][a-z0-9-]*"));
        QSet<QString> options;
        for (const QRegularExpressionMatch& m : option.globalMatch(help))
            options.insert(m.captured());
        QVERIFY(options.size() > 50); // the overview really was read
        QVERIFY(options.contains(QStringLiteral("--reachable")));
        QStringList missing;
        for (const QString& o : options) {
            // A whole word: --place must not count as mentioned by --place-z alone.
            const QRegularExpression word(QRegularExpression::escape(o) +
                                          QStringLiteral("(?![a-z0-9-])"));
            if (!man.contains(word))
                missing << o;
        }
        missing.sort();
        QVERIFY2(missing.isEmpty(), qPrintable("not in the manual page: " + missing.join(", ")));
    }
};

QTEST_GUILESS_MAIN(TestManPage)
#include "test_man_page.moc"
