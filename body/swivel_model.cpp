#include "swivel_model.h"

#include "graph/json_file.h"
#include "io/bounded_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QStringList>

#include <cmath>

namespace kg::body {

namespace {

const char* const kLimbKeys[kLimbCount] = {"left_arm", "right_arm", "left_leg", "right_leg"};
const QStringList kKinds{"zero", "constant", "cue", "residual", "ridge", "poly", "average"};

int featureIndex(bool arm, const QString& name)
{
    for (int k = 0; k < kSwivelFeatureCount; ++k)
        if (name == QLatin1String(swivelFeatureName(arm, k)))
            return k;
    return -1;
}

QString featureList(bool arm)
{
    QStringList names;
    for (int k = 0; k < kSwivelFeatureCount; ++k)
        names << QLatin1String(swivelFeatureName(arm, k));
    return names.join(QStringLiteral(", "));
}

} // namespace

QJsonObject SwivelModel::toJson() const
{
    QJsonObject limbs;
    for (int l = 0; l < kLimbCount; ++l) {
        if (!given[size_t(l)])
            continue;   // as read: a limb the file left out stays out
        const LimbSwivelModel& m = limb[size_t(l)];
        QJsonObject weights, square;
        for (int k = 0; k < kSwivelFeatureCount; ++k) {
            const QLatin1String name(swivelFeatureName(isArm(Limb(l)), k));
            if (m.weight[size_t(k)] != 0.0)
                weights.insert(name, m.weight[size_t(k)]);
            if (m.square[size_t(k)] != 0.0)
                square.insert(name, m.square[size_t(k)]);
        }
        QJsonObject lo{{"kind", m.kind}, {"intercept", m.intercept}, {"weights", weights}, {"lambda", m.lambda},
                       {"frames", m.frames}};
        if (!square.isEmpty())
            lo.insert("square", square);
        if (!m.members.isEmpty())
            lo.insert("members", QJsonArray::fromStringList(m.members));
        limbs.insert(QLatin1String(kLimbKeys[l]), lo);
    }
    return QJsonObject{{"format", "kinegraph-swivel-model"},
                       {"version", 1},
                       {"units", QJsonObject{{"ua", "deg"}, {"features", "see body/swivel_features.h"}}},
                       {"note", note},
                       {"limbs", limbs}};
}

bool SwivelModel::fromJson(const QJsonObject& o, SwivelModel* out, QString* error)
{
    auto fail = [&](const QString& path, const QString& why) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (o.value("format").toString() != QLatin1String("kinegraph-swivel-model"))
        return fail("$.format", QStringLiteral("expected \"kinegraph-swivel-model\""));
    if (!o.value("version").isDouble() || o.value("version").toDouble() != 1.0)
        return fail("$.version", QStringLiteral("this build reads version 1"));
    if (o.contains("note") && !o.value("note").isString())
        return fail("$.note", QStringLiteral("expected a string"));
    if (!o.value("limbs").isObject())
        return fail("$.limbs", QStringLiteral("expected an object with left_arm, right_arm, left_leg, right_leg"));
    SwivelModel m;
    m.given.fill(false);
    m.note = o.value("note").toString();
    const QJsonObject limbs = o.value("limbs").toObject();
    for (auto it = limbs.begin(); it != limbs.end(); ++it) {
        int l = 0;
        while (l < kLimbCount && it.key() != QLatin1String(kLimbKeys[l]))
            ++l;
        const QString path = QStringLiteral("$.limbs.%1").arg(io::quoteInput(it.key()));
        if (l == kLimbCount)
            return fail(path, QStringLiteral("not a limb (left_arm, right_arm, left_leg, right_leg)"));
        if (!it.value().isObject())
            return fail(path, QStringLiteral("expected an object"));
        const QJsonObject lo = it.value().toObject();
        LimbSwivelModel& lm = m.limb[size_t(l)];
        m.given[size_t(l)] = true;
        lm.kind = lo.value("kind").toString();
        if (!kKinds.contains(lm.kind))
            return fail(path + ".kind", QStringLiteral("expected one of %1").arg(kKinds.join(", ")));
        for (const char* key : {"intercept", "lambda", "frames"})
            if (lo.contains(key) && (!lo.value(key).isDouble() || !std::isfinite(lo.value(key).toDouble())))
                return fail(path + "." + key, QStringLiteral("expected a finite number"));
        lm.intercept = lo.value("intercept").toDouble(0.0);
        lm.lambda = lo.value("lambda").toDouble(0.0);
        lm.frames = lo.value("frames").toInt(0);
        const bool arm = isArm(Limb(l));
        for (const char* key : {"weights", "square"}) {
            if (lo.contains(key) && !lo.value(key).isObject())
                return fail(path + "." + key, QStringLiteral("expected an object of feature: weight"));
            const QJsonObject w = lo.value(key).toObject();
            SwivelFeatures& into = QLatin1String(key) == QLatin1String("weights") ? lm.weight : lm.square;
            for (auto wi = w.begin(); wi != w.end(); ++wi) {
                const QString wpath = QStringLiteral("%1.%2.%3").arg(path, QLatin1String(key), io::quoteInput(wi.key()));
                const int k = featureIndex(arm, wi.key());
                if (k < 0)
                    return fail(wpath, QStringLiteral("not a feature of the %1 (%2)").arg(arm ? "arms" : "legs", featureList(arm)));
                if (!wi.value().isDouble() || !std::isfinite(wi.value().toDouble()))
                    return fail(wpath, QStringLiteral("expected a finite number"));
                into[size_t(k)] = wi.value().toDouble();
            }
        }
        if (lo.contains("members")) {
            const QJsonValue mv = lo.value("members");
            if (!mv.isArray())
                return fail(path + ".members", QStringLiteral("expected an array of candidate names"));
            const QJsonArray ma = mv.toArray();
            for (qsizetype i = 0; i < ma.size(); ++i) {
                if (!ma[i].isString())
                    return fail(QStringLiteral("%1.members[%2]").arg(path).arg(i), QStringLiteral("expected a string"));
                lm.members << ma[i].toString();
            }
        }
        // A limb that is not "zero" is its intercept and weights: left out, they would be
        // invented as 0 (issue 24's rule), so they are required (Kinegraph writes both).
        if (lm.kind != QLatin1String("zero"))
            for (const char* key : {"intercept", "weights"})
                if (!lo.contains(key))
                    return fail(path + "." + key, QStringLiteral("missing (a %1 limb gives its intercept and weights; "
                                                                 "only a \"zero\" limb may leave them out)")
                                                      .arg(lm.kind));
    }
    *out = m;
    return true;
}

bool SwivelModel::load(const QString& path, SwivelModel* out, QString* error)
{
    QJsonDocument doc;
    if (!readJsonFile(path, &doc, error))
        return false;
    QString why;
    if (!doc.isObject() || !fromJson(doc.object(), out, &why)) {
        *error = QStringLiteral("%1: %2").arg(path, doc.isObject() ? why : QStringLiteral("$: expected an object"));
        return false;
    }
    return true;
}

bool SwivelModel::save(const QString& path, QString* error) const
{
    QSaveFile f(path);
    const QByteArray text = QJsonDocument(toJson()).toJson();
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::body
