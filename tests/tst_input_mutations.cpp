// The mutation suite of every file loader (issue 11): from real files of each format
// (the examples, the fuzz corpus) a fixed-seed set of damaged and extreme variants
// is written to disk and loaded through the loader's own file entry point, as a user
// would. Classes: truncation, bit flips, a number replaced by an extreme (nan, inf,
// -inf, 1e308, -1e308, 1e-300, 0, -1), a line or JSON key removed, a JSON value of
// the wrong type, and special files (/dev/zero, /dev/urandom, a link to /dev/zero, a
// FIFO, a folder, an empty file). Every case must be either refused -- one line that
// names the file, under 600 characters, within 2 s -- or accepted with finite
// contents. Counts per class and outcome are printed (qInfo) for the record. Issue
// 24 added the duplicate-key class on every JSON format and the well-formed files
// that mean nothing (meaninglessButWellFormed), each beside a neighbour that loads.
#include "body/body_file.h"
#include "body/regression.h"
#include "body/swivel_model.h"
#include "fitting/delimited_table.h"
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "mocap/amc_reader.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_reader.h"
#include "nodes/builtin_library.h"
#include "take/take.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>
#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

using namespace kg;

namespace {

struct Outcome {
    bool ok = false;
    QString error;
    bool finite = true;   // when ok: what was loaded is finite
};

using Loader = std::function<Outcome(const QString& path)>;

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Byte ranges of the numbers in a text (for the "extreme number" class).
std::vector<std::pair<int, int>> numberSpans(const QByteArray& text)
{
    static const QRegularExpression re(QStringLiteral("-?\\d+(\\.\\d+)?([eE][-+]?\\d+)?"));
    std::vector<std::pair<int, int>> spans;
    const QString s = QString::fromLatin1(text);
    for (auto it = re.globalMatch(s); it.hasNext();) {
        const auto m = it.next();
        spans.emplace_back(int(m.capturedStart()), int(m.capturedLength()));
    }
    return spans;
}

// Removes or retypes one key of a JSON object tree, picked by index in a depth-first walk.
bool editJson(QJsonValue& v, int& index, bool remove, const QJsonValue& replacement)
{
    if (v.isObject()) {
        QJsonObject o = v.toObject();
        for (const QString& key : o.keys()) {
            if (index-- == 0) {
                if (remove)
                    o.remove(key);
                else
                    o[key] = replacement;
                v = o;
                return true;
            }
            QJsonValue child = o[key];
            if (editJson(child, index, remove, replacement)) {
                o[key] = child;
                v = o;
                return true;
            }
        }
    } else if (v.isArray()) {
        QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            QJsonValue child = a[i];
            if (editJson(child, index, remove, replacement)) {
                a[i] = child;
                v = a;
                return true;
            }
        }
    }
    return false;
}

Outcome takeOutcome(const QString& path)
{
    take::Take t;
    Outcome o;
    o.ok = take::loadTake(path, &t, &o.error);
    if (o.ok) {
        o.finite = std::isfinite(t.rate) && t.rate > 0;
        for (double time : t.times)
            o.finite = o.finite && std::isfinite(time);
        for (const auto& tracker : t.samples)
            for (const TrackerSample& s : tracker)
                if (s.valid)
                    o.finite = o.finite && s.pose.position.allFinite() && s.pose.rotation.coeffs().allFinite();
    }
    return o;
}

Outcome regressionOutcome(const QString& path)
{
    body::RegressionSet set;
    Outcome o;
    o.ok = body::RegressionSet::load(path, &set, &o.error);
    if (o.ok)
        for (const auto& c : set.cases)
            for (const auto& f : c.limb)
                if (f)
                    for (double k : f->coefficients)
                        o.finite = o.finite && std::isfinite(k);
    return o;
}

Outcome bodyOutcome(const QString& path)
{
    body::BodyDimensions d;
    Outcome o;
    o.ok = body::loadBodyFile(path, &d, &o.error);
    if (o.ok) {
        const QJsonObject j = d.toJson();
        for (const QString& k : j.keys()) {
            const QJsonValue v = j[k];
            if (v.isDouble())
                o.finite = o.finite && std::isfinite(v.toDouble());
            for (const QJsonValue& e : v.toArray())
                o.finite = o.finite && (!e.isDouble() || std::isfinite(e.toDouble()));
        }
    }
    return o;
}

Outcome asfOutcome(const QString& path)
{
    Outcome o;
    const auto s = mocap::readAsfFile(path, &o.error);
    o.ok = bool(s);
    if (s)
        for (const auto& b : s->bones)
            o.finite = o.finite && b.direction.allFinite() && std::isfinite(b.length) && b.axisDegrees.allFinite();
    return o;
}

Outcome modelOutcome(const QString& path)
{
    body::SwivelModel m;
    Outcome o;
    o.ok = body::SwivelModel::load(path, &m, &o.error);
    return o;
}

} // namespace

class TestInputMutations : public QObject {
    Q_OBJECT

    NodeRegistry registry_;
    QTemporaryDir dir_;
    std::map<QString, std::map<QString, int>> counts_;   // class -> outcome -> cases
    int cases_ = 0;

    void check(const QString& format, const QString& kind, const QString& path, const Loader& load)
    {
        QElapsedTimer t;
        t.start();
        const Outcome o = load(path);
        const qint64 ms = t.elapsed();
        ++cases_;
        const QString where = QStringLiteral("%1 %2 (%3)").arg(format, kind, path);
        QVERIFY2(ms < 2000, qPrintable(QStringLiteral("%1: took %2 ms").arg(where).arg(ms)));
        if (o.ok) {
            QVERIFY2(o.finite, qPrintable(where + QStringLiteral(": accepted with contents that are not finite")));
            ++counts_[kind][QStringLiteral("accepted")];
            return;
        }
        QVERIFY2(o.error.contains(path), qPrintable(where + QStringLiteral(": the error does not name the file: ") + o.error.left(300)));
        QVERIFY2(!o.error.contains('\n'), qPrintable(where + QStringLiteral(": the error is not one line: ") + o.error.left(300)));
        QVERIFY2(o.error.size() < 600,
                 qPrintable(where + QStringLiteral(": the error is %1 characters: ").arg(o.error.size()) + o.error.left(200)));
        ++counts_[kind][QStringLiteral("refused")];
    }

    QString write(const QString& name, const QByteArray& bytes)
    {
        const QString path = dir_.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly | QIODevice::Truncate);
        f.write(bytes);
        return path;
    }

    // Every class of mutation of `seed` (a file of `format`, extension `ext`).
    void mutateFile(const QString& format, const QString& ext, const QString& seedPath, bool json, const Loader& load)
    {
        const QByteArray seed = readAll(seedPath);
        QVERIFY2(!seed.isEmpty(), qPrintable(seedPath));
        std::mt19937 rng(1234);
        check(format, QStringLiteral("original"), seedPath, load);
        int n = 0;
        auto variant = [&](const QString& kind, const QByteArray& bytes) {
            const QString path = write(QStringLiteral("%1-%2-%3.%4").arg(format, kind).arg(n++).arg(ext), bytes);
            check(format, kind, path, load);
        };
        for (int i = 0; i < 6; ++i)
            variant(QStringLiteral("truncated"), seed.left(qsizetype(rng() % std::uint32_t(seed.size()))));
        for (int i = 0; i < 6; ++i) {
            QByteArray b = seed;
            for (int k = 0; k < 3; ++k)
                b[qsizetype(rng() % std::uint32_t(b.size()))] ^= char(1u << (rng() % 8));
            variant(QStringLiteral("bit-flips"), b);
        }
        const auto spans = numberSpans(seed);
        const char* extremes[] = {"nan", "inf", "-inf", "1e308", "-1e308", "1e-300", "0", "-1"};
        if (!spans.empty())
            for (int i = 0; i < 16; ++i) {
                const auto [at, len] = spans[rng() % spans.size()];
                QByteArray b = seed;
                b.replace(at, len, extremes[i % 8]);
                variant(QStringLiteral("extreme-number"), b);
            }
        if (json) {
            QJsonDocument doc = QJsonDocument::fromJson(seed);
            QJsonValue root = doc.isObject() ? QJsonValue(doc.object()) : QJsonValue(doc.array());
            const QJsonValue wrong[] = {QJsonValue(QStringLiteral("x")), QJsonValue(1), QJsonValue(QJsonArray()),
                                        QJsonValue(QJsonObject()), QJsonValue(true), QJsonValue(QStringLiteral("yes"))};
            for (int i = 0; i < 8; ++i) {
                QJsonValue v = root;
                int index = int(rng() % 40);
                if (editJson(v, index, true, {}))
                    variant(QStringLiteral("missing-field"), QJsonDocument(v.toObject()).toJson());
            }
            for (int i = 0; i < 8; ++i) {
                QJsonValue v = root;
                int index = int(rng() % 40);
                if (editJson(v, index, false, wrong[i % 6]))
                    variant(QStringLiteral("mistyped-field"), QJsonDocument(v.toObject()).toJson());
            }
            // A member given twice (issue 24): the last would silently win, so it must
            // be refused, naming the key. A scalar member line ending in ',' is repeated.
            static const QRegularExpression member(QStringLiteral("^[ \\t]*\"([^\"\\n]+)\": [^\\[{\\n]*,$"),
                                                   QRegularExpression::MultilineOption);
            const QString text = QString::fromUtf8(QJsonDocument(root.isObject() ? QJsonDocument(root.toObject())
                                                                                  : QJsonDocument(root.toArray())).toJson());
            int repeated = 0;
            for (auto it = member.globalMatch(text); it.hasNext() && repeated < 3;) {
                const QRegularExpressionMatch m = it.next();
                if (rng() % 3 != 0)
                    continue;
                QString twice = text;
                twice.insert(m.capturedEnd(0), QLatin1Char('\n') + m.captured(0));
                const QString path = write(QStringLiteral("%1-duplicate-key-%2.%3").arg(format).arg(repeated).arg(ext), twice.toUtf8());
                check(format, QStringLiteral("duplicate-key"), path, load);
                const Outcome o = load(path);
                QVERIFY2(!o.ok && o.error.contains(QStringLiteral("duplicate key \"%1\"").arg(m.captured(1))),
                         qPrintable(path + ": " + o.error.left(300)));
                ++repeated;
            }
        } else {
            const QList<QByteArray> lines = seed.split('\n');
            for (int i = 0; i < 8; ++i) {
                QList<QByteArray> l = lines;
                l.removeAt(qsizetype(rng() % std::uint32_t(l.size())));
                variant(QStringLiteral("missing-line"), l.join('\n'));
            }
            variant(QStringLiteral("long-line"), seed.left(40) + QByteArray(2'000'000, 'x') + seed.mid(40));
            QByteArray cr = seed;
            variant(QStringLiteral("cr-only"), cr.replace('\n', '\r'));
        }
    }

    void specialFiles(const QString& format, const QString& ext, const Loader& load)
    {
        const QString link = dir_.filePath(QStringLiteral("%1-zero-link.%2").arg(format, ext));
        QFile::link(QStringLiteral("/dev/zero"), link);
        const QString fifo = dir_.filePath(QStringLiteral("%1-fifo.%2").arg(format, ext));
        ::mkfifo(QFile::encodeName(fifo).constData(), 0600);
        const QString folder = dir_.filePath(QStringLiteral("%1-folder.%2").arg(format, ext));
        QDir().mkpath(folder);
        for (const QString& path : {QStringLiteral("/dev/zero"), QStringLiteral("/dev/urandom"), link, fifo, folder,
                                    write(QStringLiteral("%1-empty.%2").arg(format, ext), {})})
            check(format, QStringLiteral("special-file"), path, load);
    }

    Loader graphLoader()
    {
        return [this](const QString& path) {
            GraphDocument doc(registry_);
            const GraphLoadResult r = loadGraph(path, doc);
            Outcome o;
            o.ok = r.ok;
            if (!r.ok) {
                QStringList lines;
                for (const auto& e : r.errors)
                    lines << e.text();
                o.error = lines.value(0);   // each error is its own line; the first is what the CLI shows first
                for (const QString& l : lines)
                    if (l.contains('\n') || l.size() >= 600 || !l.contains(path))
                        o.error = l;
            }
            return o;
        };
    }

private slots:
    void initTestCase()
    {
        nodes::registerBuiltinNodes(registry_);
        QVERIFY(dir_.isValid());
    }

    void graphs()
    {
        const Loader load = graphLoader();
        for (const char* name : {"sword-fitted.kgraph", "golf.kgraph", "turning-tracker.kgraph"})
            mutateFile(QStringLiteral("graph"), QStringLiteral("kgraph"), QStringLiteral(KG_SOURCE_DIR "/examples/graphs/") + name, true, load);
        specialFiles(QStringLiteral("graph"), QStringLiteral("kgraph"), load);
    }

    void takes()
    {
        const Loader load = takeOutcome;
        // The sword take cut to 300 lines keeps each case fast.
        const QList<QByteArray> lines = readAll(QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv")).split('\n');
        const QString sword = write(QStringLiteral("sword-300.csv"), lines.mid(0, 300).join('\n') + '\n');
        mutateFile(QStringLiteral("take"), QStringLiteral("csv"), sword, false, load);
        mutateFile(QStringLiteral("take"), QStringLiteral("csv"), QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/take/minimal.csv"), false, load);
        specialFiles(QStringLiteral("take"), QStringLiteral("csv"), load);
    }

    void bvhFiles()
    {
        const Loader load = [](const QString& path) {
            Outcome o;
            const auto clip = mocap::readBvhFile(path, &o.error);
            o.ok = bool(clip);
            if (clip) {
                o.finite = std::isfinite(clip->frameTime) && clip->frameTime > 0;
                for (double v : clip->values)
                    o.finite = o.finite && std::isfinite(v);
                for (const auto& j : clip->joints)
                    o.finite = o.finite && j.offset.allFinite();
            }
            return o;
        };
        mutateFile(QStringLiteral("bvh"), QStringLiteral("bvh"), QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/bvh/two-joints.bvh"), false, load);
        specialFiles(QStringLiteral("bvh"), QStringLiteral("bvh"), load);
    }

    void asfAndAmcFiles()
    {
        const QString asfSeed = QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/asf/two-bones.asf");
        const Loader asf = asfOutcome;
        mutateFile(QStringLiteral("asf"), QStringLiteral("asf"), asfSeed, false, asf);
        specialFiles(QStringLiteral("asf"), QStringLiteral("asf"), asf);
        QString why;
        const auto skeleton = mocap::readAsfFile(asfSeed, &why);
        QVERIFY2(skeleton, qPrintable(why));
        const Loader amc = [&skeleton](const QString& path) {
            Outcome o;
            const auto clip = mocap::readAmcFile(path, *skeleton, &o.error);
            o.ok = bool(clip);
            if (clip)
                for (double v : clip->values)
                    o.finite = o.finite && std::isfinite(v);
            return o;
        };
        mutateFile(QStringLiteral("amc"), QStringLiteral("amc"), QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/amc/two-bones.amc"), false, amc);
        specialFiles(QStringLiteral("amc"), QStringLiteral("amc"), amc);
    }

    void regressionSets()
    {
        const Loader load = regressionOutcome;
        for (const char* name : {"sword.json", "golf.json"})
            mutateFile(QStringLiteral("regression"), QStringLiteral("json"), QStringLiteral(KG_SOURCE_DIR "/examples/regressions/") + name, true, load);
        specialFiles(QStringLiteral("regression"), QStringLiteral("json"), load);
    }

    void bodyFiles()
    {
        const Loader load = bodyOutcome;
        for (const char* name : {"sword-02_07.body.json", "bat-124_08.body.json"})
            mutateFile(QStringLiteral("body"), QStringLiteral("json"), QStringLiteral(KG_SOURCE_DIR "/examples/takes/") + name, true, load);
        specialFiles(QStringLiteral("body"), QStringLiteral("json"), load);
    }

    void csvTables()
    {
        const Loader load = [](const QString& path) {
            fitting::NumericColumns table;
            Outcome o;
            o.ok = fitting::readNumericColumns(path, {QStringLiteral("a"), QStringLiteral("b")}, &table, &o.error);
            if (o.ok)
                o.finite = table.values.allFinite();
            return o;
        };
        QByteArray csv = "a,b,c\n";
        for (int i = 0; i < 60; ++i)
            csv += QByteArray::number(i) + ',' + QByteArray::number(0.5 * i * i) + ',' + QByteArray::number(-i) + '\n';
        mutateFile(QStringLiteral("csv"), QStringLiteral("csv"), write(QStringLiteral("table.csv"), csv), false, load);
        specialFiles(QStringLiteral("csv"), QStringLiteral("csv"), load);
    }

    // Issue 24's classes: files that parse but mean nothing. Each is refused with its
    // reason (one line naming the file, as every refusal here), beside a legitimate
    // neighbour that must still load. Made from the same seeds as the mutations.
    void meaninglessButWellFormed()
    {
        struct Case {
            const char* name;
            const char* format;
            const char* ext;
            QByteArray bad, good;
            const char* why;   // in the refusal
            Loader load;
        };
        const auto replaced = [](QByteArray text, const QByteArray& from, const QByteArray& to) {
            const qsizetype at = text.indexOf(from);
            return at < 0 ? QByteArray() : text.replace(at, from.size(), to);
        };
        const QByteArray take = readAll(QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/take/minimal.csv"));
        const QByteArray body = readAll(QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.body.json"));
        const QByteArray set = readAll(QStringLiteral(KG_SOURCE_DIR "/examples/regressions/golf.json"));
        const QByteArray asf = readAll(QStringLiteral(KG_SOURCE_DIR "/fuzz/corpus/asf/two-bones.asf"));
        const QByteArray graph = readAll(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/golf.kgraph"));
        // A body rotation: the first transform's, made [2, 0, 0, 0] / [0.9995, 0, 0, 0].
        QJsonObject b = QJsonDocument::fromJson(body).object();
        QString transform;
        for (const QString& k : b.keys())
            if (b[k].isObject() && b[k].toObject().contains("rotation") && transform.isEmpty())
                transform = k;
        QVERIFY(!transform.isEmpty());
        const auto withRotation = [&](double w) {
            QJsonObject o = b;
            QJsonObject t = o[transform].toObject();
            t["rotation"] = QJsonArray{w, 0, 0, 0};
            o[transform] = t;
            return QJsonDocument(o).toJson();
        };
        QJsonObject noPosition = b;
        noPosition[transform] = QJsonObject{{"rotation", QJsonArray{1, 0, 0, 0}}};
        // A set's r2 and its cases.
        QJsonObject r = QJsonDocument::fromJson(set).object();
        const auto withR2 = [&](double r2) {
            QJsonObject o = r;
            QJsonArray cases = o["cases"].toArray();
            QJsonObject c = cases[0].toObject();
            QJsonObject left = c["left"].toObject();
            left["r2"] = r2;
            c["left"] = left;
            cases[0] = c;
            o["cases"] = cases;
            return QJsonDocument(o).toJson();
        };
        QJsonObject twice = r;
        QJsonArray cases = twice["cases"].toArray();
        cases.append(cases[0]);
        twice["cases"] = cases;
        const QByteArray model = R"({"format": "kinegraph-swivel-model", "version": 1, "limbs": {"left_leg": )";
        const std::vector<Case> all{
            {"non-unit-rotation", "body", "json", withRotation(2.0), withRotation(0.9995), "not a rotation", bodyOutcome},
            {"transform-without-position", "body", "json", QJsonDocument(noPosition).toJson(), body, ".position: missing", bodyOutcome},
            {"repeated-time", "take", "csv", replaced(take, "0.0166,", "0,"), take, "repeats the previous frame's time", takeOutcome},
            {"time-gap", "take", "csv", replaced(take, "0.0333,", "1000000,"), replaced(take, "0.0333,", "4.0166,"), "a gap above 5 s",
             takeOutcome},
            {"r2-out-of-range", "regression", "json", withR2(9e18), withR2(0.5), "expected R² as a number from 0 to 1", regressionOutcome},
            {"duplicate-case", "regression", "json", QJsonDocument(twice).toJson(), set, "a set gives each case once", regressionOutcome},
            {"model-without-intercept", "model", "json", model + R"({"kind": "ridge", "weights": {"ankle_x": 1}}}})",
             model + R"({"kind": "zero"}}})", "intercept: missing", modelOutcome},
            {"asf-root-order", "asf", "asf", replaced(asf, "TX TY TZ RX RY RZ", "TX TY RX RY RZ"), asf, "the root order lists 5", asfOutcome},
            {"graph-sport", "graph", "kgraph", replaced(graph, "\"sport\": \"golf\"", "\"sport\": \"Golf!\""), graph, "$.sport",
             graphLoader()},
        };
        for (const Case& c : all) {
            QVERIFY2(!c.bad.isEmpty() && !c.good.isEmpty(), c.name);
            const QString kind = QStringLiteral("meaningless-%1").arg(QLatin1String(c.name));
            const QString bad = write(QStringLiteral("%1-%2-bad.%3").arg(c.format, kind, c.ext), c.bad);
            const QString good = write(QStringLiteral("%1-%2-good.%3").arg(c.format, kind, c.ext), c.good);
            check(QString::fromLatin1(c.format), kind, bad, c.load);
            const Outcome refused = c.load(bad);
            QVERIFY2(!refused.ok && refused.error.contains(QString::fromUtf8(c.why)),
                     qPrintable(QStringLiteral("%1: %2").arg(bad, refused.ok ? QStringLiteral("accepted") : refused.error)));
            const Outcome accepted = c.load(good);
            QVERIFY2(accepted.ok && accepted.finite, qPrintable(QStringLiteral("%1: %2").arg(good, accepted.error)));
        }
    }

    void cleanupTestCase()
    {
        QStringList lines;
        for (const auto& [kind, outcomes] : counts_) {
            QStringList parts;
            for (const auto& [outcome, n] : outcomes)
                parts << QStringLiteral("%1 %2").arg(n).arg(outcome);
            lines << QStringLiteral("%1: %2").arg(kind, parts.join(QStringLiteral(", ")));
        }
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        qInfo("%d cases; peak memory %ld MB\n  %s", cases_, u.ru_maxrss / 1024, qPrintable(lines.join(QStringLiteral("\n  "))));
        QVERIFY2(cases_ >= 500, qPrintable(QString::number(cases_)));
        QVERIFY2(u.ru_maxrss / 1024 < 1024, "the suite grew past 1 GB");
    }
};

QTEST_GUILESS_MAIN(TestInputMutations)
#include "tst_input_mutations.moc"
