// kinegraph-fastrak-emu (KG_EMU_PATH of the test target) run as a process: a
// FASTRAK on a pseudo-terminal, for the suites that test live capture. start() waits
// for the link it prints (the stable path of its pty); the destructor kills it.
// Header-only. Test thread.
#pragma once

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace kg::test {

struct Emulator {
    QProcess process;
    QString link;

    bool start(const QStringList& args)
    {
        process.setProcessChannelMode(QProcess::SeparateChannels);
        process.start(QStringLiteral(KG_EMU_PATH), args);
        if (!process.waitForStarted(5000))
            return false;
        for (int i = 0; i < 100 && !process.canReadLine(); ++i)
            process.waitForReadyRead(100);
        link = QString::fromUtf8(process.readLine()).trimmed();
        return !link.isEmpty();
    }
    // The JSON line it prints when it ends (after waiting up to timeoutMs).
    QJsonObject finish(int timeoutMs)
    {
        if (!process.waitForFinished(timeoutMs)) {
            process.terminate();
            process.waitForFinished(5000);
        }
        const QByteArray out = process.readAllStandardOutput().trimmed();
        return QJsonDocument::fromJson(out.split('\n').last()).object();
    }
    ~Emulator()
    {
        if (process.state() != QProcess::NotRunning) {
            process.kill();
            process.waitForFinished(3000);
        }
    }
};

} // namespace kg::test
