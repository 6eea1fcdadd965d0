// The frame path stays free of Qt strings: the bodies of process(), reset(),
// adoptState() and adoptForeignState() in the node library (nodes/**) and in
// SpecNode (graph/spec_node.h) must not name QString, QLatin1String, QStringLiteral,
// QStringList, QVariant* or QByteArray. Those run on the scheduler thread, where
// copying or comparing a Qt string may allocate (a detach, a conversion) and costs
// time proportional to the text; nodes resolve strings to enums or indices in configure().
//
// The scan is textual: comments and literal contents are blanked, then each
// definition's body is found by brace matching. A helper called from a body is not
// followed (keep helpers in the same style, or inline them).
#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

namespace {

// `source` with comments and the contents of string and character literals
// replaced by spaces; newlines kept, so offsets map to the same lines.
QString blankCommentsAndLiterals(const QString& source)
{
    QString out = source;
    enum { Code, Line, Block, Str, Chr } mode = Code;
    for (qsizetype i = 0; i < out.size(); ++i) {
        const QChar c = out[i];
        const QChar next = i + 1 < out.size() ? out[i + 1] : QChar();
        switch (mode) {
        case Code:
            if (c == '/' && next == '/')
                mode = Line;
            else if (c == '/' && next == '*')
                mode = Block;
            else if (c == '"')
                mode = Str;
            else if (c == '\'')
                mode = Chr;
            if (mode == Line || mode == Block)
                out[i] = ' ';
            break;
        case Line:
            if (c == '\n')
                mode = Code;
            else
                out[i] = ' ';
            break;
        case Block:
            if (c == '*' && next == '/') {
                out[i] = out[i + 1] = ' ';
                ++i;
                mode = Code;
            } else if (c != '\n') {
                out[i] = ' ';
            }
            break;
        case Str:
        case Chr:
            if (c == '\\') {
                out[i] = ' ';
                if (i + 1 < out.size() && out[i + 1] != '\n')
                    out[++i] = ' ';
            } else if ((mode == Str && c == '"') || (mode == Chr && c == '\'')) {
                mode = Code;
            } else if (c != '\n') {
                out[i] = ' ';
            }
            break;
        }
    }
    return out;
}

// Index of the bracket closing the one at `open`, or -1.
qsizetype matching(const QString& s, qsizetype open, QChar o, QChar c)
{
    int depth = 0;
    for (qsizetype i = open; i < s.size(); ++i) {
        if (s[i] == o)
            ++depth;
        else if (s[i] == c && --depth == 0)
            return i;
    }
    return -1;
}

struct ScanResult {
    QStringList violations;   // "file:line: Token in name()"
    int bodies = 0;           // frame-path bodies scanned
};

ScanResult scanFramePath(const QString& source, const QString& fileName)
{
    static const QRegularExpression def(QStringLiteral(R"(\b(process|reset|adoptState|adoptForeignState)\s*\()"));
    static const QRegularExpression banned(
        QStringLiteral(R"(\b(QString\w*|QLatin1\w*|QVariant\w*|QByteArray\w*)\b)"));
    static const QRegularExpression trailer(QStringLiteral(R"(^(\s|\bconst\b|\boverride\b|\bfinal\b|\bnoexcept\b)*)"));
    ScanResult result;
    const QString code = blankCommentsAndLiterals(source);
    auto lineOf = [&](qsizetype pos) { return int(code.left(pos).count(QLatin1Char('\n'))) + 1; };
    for (auto m = def.globalMatch(code); m.hasNext();) {
        const QRegularExpressionMatch d = m.next();
        const qsizetype close = matching(code, d.capturedEnd() - 1, '(', ')');
        if (close < 0)
            continue;
        // A definition: the parameter list is followed (after qualifiers) by its body.
        const qsizetype after = close + 1 + trailer.match(code.mid(close + 1)).capturedLength();
        if (after >= code.size() || code[after] != '{')
            continue;   // a call or a declaration
        const qsizetype end = matching(code, after, '{', '}');
        if (end < 0)
            continue;
        ++result.bodies;
        const QString body = code.mid(after, end - after);
        for (auto b = banned.globalMatch(body); b.hasNext();) {
            const QRegularExpressionMatch t = b.next();
            result.violations << QStringLiteral("%1:%2: %3 in %4()")
                                     .arg(fileName)
                                     .arg(lineOf(after + t.capturedStart()))
                                     .arg(t.captured(1), d.captured(1));
        }
    }
    return result;
}

} // namespace

class TestFramePath : public QObject {
    Q_OBJECT

private slots:
    // The scanner finds a violation, names its line, and ignores comments, literals,
    // configure(), declarations and calls.
    void scannerCatchesViolations()
    {
        const QString sample = QStringLiteral(
            "bool configure(const ParamValues& p, QString*) override { name_ = p.string(\"x\"); return true; }\n"
            "void reset() override;\n"
            "void adoptState(Node& previous) override\n"
            "{\n"
            "    // QString in a comment is fine\n"
            "    const char* s = \"QString in a literal is fine\";\n"
            "    if (name_ == QLatin1String(\"calibrate\"))\n"
            "        reset();\n"
            "}\n"
            "void process(const FrameContext&, const PortIO& io) override { io.output<Scalar>(0) = 1; }\n"
            "void Node::reset() noexcept { QVariant v; }\n"
            "void adoptForeignState(Node& p) override { QByteArray b; }\n");
        const ScanResult r = scanFramePath(sample, QStringLiteral("sample.cpp"));
        QCOMPARE(r.bodies, 4);
        QCOMPARE(r.violations, QStringList({QStringLiteral("sample.cpp:7: QLatin1String in adoptState()"),
                                            QStringLiteral("sample.cpp:11: QVariant in reset()"),
                                            QStringLiteral("sample.cpp:12: QByteArray in adoptForeignState()")}));
    }

    void nodesKeepQtStringsOffTheFramePath()
    {
        const QString root = QStringLiteral(KG_SOURCE_DIR);
        QStringList files{root + QStringLiteral("/graph/spec_node.h")};
        for (QDirIterator it(root + QStringLiteral("/nodes"), {QStringLiteral("*.cpp"), QStringLiteral("*.h")},
                             QDir::Files, QDirIterator::Subdirectories);
             it.hasNext();)
            files << it.next();
        QStringList violations;
        int bodies = 0;
        for (const QString& path : files) {
            QFile f(path);
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
            const ScanResult r = scanFramePath(QString::fromUtf8(f.readAll()), path.mid(root.size() + 1));
            violations << r.violations;
            bodies += r.bodies;
        }
        // Every node type has a process(): a scan that finds fewer bodies is broken.
        QVERIFY2(bodies >= 36, qPrintable(QStringLiteral("only %1 frame-path bodies found").arg(bodies)));
        QVERIFY2(violations.isEmpty(), qPrintable(violations.join('\n')));
    }
};

QTEST_GUILESS_MAIN(TestFramePath)
#include "tst_frame_path.moc"
