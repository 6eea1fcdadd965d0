#include "body_file.h"

#include "graph/json_file.h"
#include "io/bounded_file.h"

#include <QJsonObject>
#include <QSaveFile>
#include <QSet>

namespace kg::body {

namespace {

// The keys a body file gives: exactly what toJson writes (one list, so the reader and
// the writer cannot disagree), and the old names of two of them.
const QStringList& bodyKeys()
{
    static const QStringList keys = BodyDimensions().toJson().keys();
    return keys;
}
const char* oldNameOf(const QString& key)
{
    return key == QLatin1String("left_hip_ps") ? "left_hip_ws" : key == QLatin1String("chest_ps") ? "chest_ws" : nullptr;
}

// Every key present, none unknown: "$.KEY: ..." or an empty string.
QString checkKeys(const QJsonObject& o)
{
    QSet<QString> known;
    for (const QString& key : bodyKeys()) {
        known.insert(key);
        const char* old = oldNameOf(key);
        if (old)
            known.insert(QLatin1String(old));
        if (!o.contains(key) && !(old && o.contains(QLatin1String(old))))
            return QStringLiteral("$.%1: missing (a body file gives every dimension: %2; convert writes whole ones)")
                .arg(key, bodyKeys().join(QLatin1String(", ")));
    }
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            return QStringLiteral("$.%1: not a body dimension (known: %2)")
                .arg(io::quoteInput(it.key()), bodyKeys().join(QLatin1String(", ")));
    return {};
}

} // namespace

bool loadBodyFile(const QString& path, BodyDimensions* out, QString* error)
{
    QJsonDocument doc;
    if (!readJsonFile(path, &doc, error))
        return false;
    auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (!doc.isObject())
        return fail(QStringLiteral("$: expected a JSON object of body dimensions"));
    if (const QString why = checkKeys(doc.object()); !why.isEmpty())
        return fail(why);
    QString why;
    if (!BodyDimensions::fromJson(doc.object(), out, &why))
        return fail(why);
    return true;
}

bool saveBodyFile(const QString& path, const BodyDimensions& dims, QString* error)
{
    QSaveFile f(path);
    const QByteArray text = QJsonDocument(dims.toJson()).toJson(QJsonDocument::Indented);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::body
