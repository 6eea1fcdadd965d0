// kinegraph-cli (KG_CLI_PATH of the test target) run as a separate process, for the
// suites that test the command line. Plugins from the environment are switched off
// (KINEGRAPH_PLUGIN_PATH empty). Control (test) thread.
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace kg::test {

struct CliProcessResult {
    int exitCode = -1;   // -1: it did not start, or did not exit normally in time (killed)
    QByteArray out;
    QByteArray err;
};

inline CliProcessResult runCliProcess(const QStringList& args, int timeoutMs = 60000)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("KINEGRAPH_PLUGIN_PATH", QString());
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(KG_CLI_PATH), args);
    CliProcessResult r;
    if (!p.waitForStarted(10000) || !p.waitForFinished(timeoutMs) || p.exitStatus() != QProcess::NormalExit) {
        p.kill();
        p.waitForFinished(5000);
        return r;   // exitCode -1: the callers' checks fail
    }
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace kg::test
