#include "body_file.h"

#include "graph/json_file.h"

#include <QJsonObject>
#include <QSaveFile>

namespace kg::body {

bool loadBodyFile(const QString& path, BodyDimensions* out, QString* error)
{
    QJsonDocument doc;
    if (!readJsonFile(path, &doc, error))
        return false;
    if (!doc.isObject()) {
        if (error)
            *error = QStringLiteral("%1: $: expected a JSON object of body dimensions").arg(path);
        return false;
    }
    QString why;
    if (!BodyDimensions::fromJson(doc.object(), out, &why)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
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
