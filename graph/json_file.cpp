#include "json_file.h"

#include "io/bounded_file.h"

#include <QFile>
#include <QJsonParseError>

namespace kg {

QString textPosition(const QByteArray& text, int offset)
{
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QStringLiteral("line %1, column %2 (byte %3)").arg(line).arg(column).arg(offset);
}

bool parseJson(const QByteArray& json, QJsonDocument* out, QString* error)
{
    QJsonParseError perr;
    *out = QJsonDocument::fromJson(json, &perr);
    if (perr.error == QJsonParseError::NoError)
        return true;
    if (error)
        *error = QStringLiteral("not valid JSON: %1 at %2").arg(perr.errorString(), textPosition(json, perr.offset));
    return false;
}

bool readJsonFile(const QString& path, QJsonDocument* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Json, &bytes, error))
        return false;
    QString why;
    if (!parseJson(bytes, out, &why)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    return true;
}

} // namespace kg
