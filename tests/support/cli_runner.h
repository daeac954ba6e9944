#pragma once

// Runs geocover-cli (the build tree's) as a child process and captures what it says: the tests
// that drive the command line end to end share this instead of each keeping a copy.
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

namespace geocover::testing {

/// The exit status (−1: did not finish in time, −2: crashed) and both streams.
struct CliRun {
    int status = -1;
    QByteArray out, err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

/// `program` with `args`, waited for up to `timeoutMs`.
inline CliRun runProgram(const QString& program, const QStringList& args, int timeoutMs = 120000) {
    QProcess p;
    p.setProgram(program);
    p.setArguments(args);
    p.start();
    CliRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// geocover-cli with `args`, waited for up to `timeoutMs`.
inline CliRun runCli(const QStringList& args, int timeoutMs = 120000) {
    return runProgram(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"), args, timeoutMs);
}

/// A project planned as the report tests need it: `project new` on `panel` (e.g.
/// {"--sample", "flat-plate"} or {"--panel", file}) with one indirect grid from the panel's
/// top, then `project run`, written to `project`. What went wrong, or empty when it worked.
inline QByteArray writePlannedProject(const QStringList& panel, const QString& project) {
    const CliRun made =
        runCli(QStringList{"project", "new"} + panel +
                   QStringList{"--start", "0,0,0", "--criterion", "indirect", "-o", project},
               300000);
    if (made.status != 0)
        return "project new: " + made.err;
    const CliRun planned = runCli({"project", "run", project}, 300000);
    return planned.status == 0 ? QByteArray() : "project run: " + planned.err;
}

} // namespace geocover::testing
