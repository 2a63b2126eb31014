// balance-studio run as a separate process, the way a script runs it, for the tests/app tests.
#pragma once

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace app_test {

//! The whole of `path`, or nothing when it cannot be read (a file the program wrote, or not).
inline QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

//! Writes `data` to `path` for a test, or stops the test.
inline void writeAll(const QString &path, const QByteArray &data)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(data) != data.size())
        qFatal("cannot write %s", qPrintable(path));
}

inline constexpr int kTimeoutMs = 120000; // only against hangs

struct Run
{
    int exitCode = -1; //!< -2 when the program crashed or hung
    QByteArray out;
    QByteArray err;
    QStringList errLines() const
    {
        return QString::fromUtf8(err).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    }
    QString describe() const
    {
        return QStringLiteral("exit %1\nstdout: %2\nstderr: %3")
            .arg(exitCode)
            .arg(QString::fromUtf8(out), QString::fromUtf8(err));
    }
};

//! Runs the program in English; `noDisplay` removes every variable Qt could find a display
//! with, as on a server.
inline Run runApp(const QStringList &arguments, bool noDisplay = true)
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LANG"), QStringLiteral("C"));
    if (noDisplay)
        for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(QLatin1String(name));
    process.setProcessEnvironment(env);
    process.start(QStringLiteral(BS_APP_BINARY), arguments);
    Run run;
    if (!process.waitForFinished(kTimeoutMs) || process.exitStatus() != QProcess::NormalExit) {
        process.kill();
        run.exitCode = -2;
    } else {
        run.exitCode = process.exitCode();
    }
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

inline QString example(const char *file)
{
    return QStringLiteral(BS_SOURCE_DIR "/assets/examples/") + QLatin1String(file);
}

} // namespace app_test
