#include "params.h"

#include "resource_cache.h"

#include "io/bounded_file.h"

#include <QDir>

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace kg {

QString resolveFilePath(const QString& path, const QString& baseDirectory)
{
    if (path.isEmpty() || isMemoryResource(path) || !QDir::isRelativePath(path) || baseDirectory.isEmpty())
        return path;
    return QDir(baseDirectory).filePath(path);
}

QString paramTypeName(ParamType t)
{
    switch (t) {
    case ParamType::Bool: return QStringLiteral("bool");
    case ParamType::Int: return QStringLiteral("int");
    case ParamType::Scalar: return QStringLiteral("scalar");
    case ParamType::Enum: return QStringLiteral("enum");
    case ParamType::String: return QStringLiteral("string");
    case ParamType::Vec3: return QStringLiteral("vec3");
    }
    return QStringLiteral("?");
}

namespace {

bool toNumber(const QVariant& v, double* out)
{
    if (v.typeId() == QMetaType::QString) {
        bool ok = false;
        *out = v.toString().trimmed().toDouble(&ok);
        return ok;
    }
    if (v.typeId() == QMetaType::Bool)
        return false;
    bool ok = false;
    *out = v.toDouble(&ok);
    return ok;
}

bool inRange(const ParamSpec& spec, double x, QString* error)
{
    if (!std::isfinite(x)) {
        *error = QStringLiteral("%1 is not a finite number").arg(x);
        return false;
    }
    if (x < spec.min || x > spec.max) {
        *error = QStringLiteral("%1 is outside the range [%2, %3]%4")
                     .arg(x).arg(spec.min).arg(spec.max)
                     .arg(spec.unit.isEmpty() ? QString() : QStringLiteral(" ") + spec.unit);
        return false;
    }
    return true;
}

} // namespace

std::optional<QVariant> checkParamValue(const ParamSpec& spec, const QVariant& value, QString* error)
{
    QString dummy;
    QString& err = error ? *error : dummy;
    switch (spec.type) {
    case ParamType::Bool: {
        if (value.typeId() == QMetaType::Bool)
            return value;
        const QString s = value.toString().trimmed().toLower();
        if (s == "true" || s == "1" || s == "yes" || s == "on")
            return QVariant(true);
        if (s == "false" || s == "0" || s == "no" || s == "off")
            return QVariant(false);
        err = QStringLiteral("expected a bool (true/false), got '%1'").arg(io::quoteInput(value.toString()));
        return std::nullopt;
    }
    case ParamType::Int: {
        double x = 0;
        if (!toNumber(value, &x) || x != std::floor(x)) {
            err = QStringLiteral("expected an integer, got '%1'").arg(io::quoteInput(value.toString()));
            return std::nullopt;
        }
        if (!inRange(spec, x, &err))
            return std::nullopt;
        return QVariant(static_cast<qlonglong>(x));
    }
    case ParamType::Scalar: {
        double x = 0;
        if (!toNumber(value, &x)) {
            err = QStringLiteral("expected a number, got '%1'").arg(io::quoteInput(value.toString()));
            return std::nullopt;
        }
        if (!inRange(spec, x, &err))
            return std::nullopt;
        return QVariant(x);
    }
    case ParamType::Enum: {
        const QString s = value.toString();
        if (!spec.enumValues.contains(s)) {
            err = QStringLiteral("expected one of %1, got '%2'").arg(spec.enumValues.join(", "), io::quoteInput(s));
            return std::nullopt;
        }
        return QVariant(s);
    }
    case ParamType::String:
        if (value.typeId() != QMetaType::QString) {
            err = QStringLiteral("expected a string");
            return std::nullopt;
        }
        return value;
    case ParamType::Vec3: {
        QVariantList parts;
        if (value.typeId() == QMetaType::QString) {
            for (const QString& p : value.toString().split(','))
                parts << p;
        } else {
            parts = value.toList();
        }
        if (parts.size() != 3) {
            err = QStringLiteral("expected a vec3 as three numbers (x,y,z)");
            return std::nullopt;
        }
        QVariantList out;
        for (const QVariant& p : parts) {
            double x = 0;
            if (!toNumber(p, &x) || !std::isfinite(x)) {
                err = QStringLiteral("vec3 component '%1' is not a finite number").arg(io::quoteInput(p.toString()));
                return std::nullopt;
            }
            if (!inRange(spec, x, &err))
                return std::nullopt;
            out << x;
        }
        return QVariant(out);
    }
    }
    err = QStringLiteral("unknown parameter type");
    return std::nullopt;
}

namespace {

bool isJsonNumber(const QVariant& v)
{
    const int t = v.typeId();
    return t == QMetaType::Double || t == QMetaType::LongLong || t == QMetaType::Int || t == QMetaType::ULongLong;
}

QString describeJson(const QVariant& v)
{
    switch (v.typeId()) {
    case QMetaType::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QMetaType::QString: return QStringLiteral("the string \"%1\"").arg(io::quoteInput(v.toString()));
    case QMetaType::QVariantList: return QStringLiteral("an array of %1").arg(v.toList().size());
    case QMetaType::QVariantMap: return QStringLiteral("an object");
    case QMetaType::Nullptr: return QStringLiteral("null");
    default: break;
    }
    if (isJsonNumber(v))
        return QStringLiteral("the number %1").arg(v.toDouble());
    return QStringLiteral("a %1").arg(QString::fromLatin1(v.typeName()));
}

} // namespace

bool checkParamJsonType(const ParamSpec& spec, const QVariant& v, QString* error)
{
    QString expected;
    switch (spec.type) {
    case ParamType::Bool:
        if (v.typeId() == QMetaType::Bool)
            return true;
        expected = QStringLiteral("true or false");
        break;
    case ParamType::Int:
    case ParamType::Scalar:
        if (isJsonNumber(v))
            return true;
        expected = spec.type == ParamType::Int ? QStringLiteral("an integer") : QStringLiteral("a number");
        break;
    case ParamType::Enum:
    case ParamType::String:
        if (v.typeId() == QMetaType::QString)
            return true;
        expected = spec.type == ParamType::Enum ? QStringLiteral("one of %1 (a string)").arg(spec.enumValues.join(", "))
                                                : QStringLiteral("a string");
        break;
    case ParamType::Vec3: {
        const QVariantList l = v.toList();
        if (v.typeId() == QMetaType::QVariantList && l.size() == 3
            && std::all_of(l.begin(), l.end(), [](const QVariant& c) { return isJsonNumber(c); }))
            return true;
        expected = QStringLiteral("an array of three numbers [x, y, z]");
        break;
    }
    }
    if (error)
        *error = QStringLiteral("expected %1, got %2").arg(expected, describeJson(v));
    return false;
}

QJsonValue paramToJson(const ParamSpec& spec, const QVariant& canonical)
{
    switch (spec.type) {
    case ParamType::Bool: return canonical.toBool();
    case ParamType::Int: return canonical.toLongLong();
    case ParamType::Scalar: return canonical.toDouble();
    case ParamType::Enum:
    case ParamType::String: return canonical.toString();
    case ParamType::Vec3: {
        QJsonArray a;
        for (const QVariant& v : canonical.toList())
            a.append(v.toDouble());
        return a;
    }
    }
    return QJsonValue();
}

Vec3 ParamValues::vec3(const QString& name) const
{
    const QVariantList l = values_.value(name).toList();
    if (l.size() != 3)
        return Vec3::Zero();
    return Vec3(l[0].toDouble(), l[1].toDouble(), l[2].toDouble());
}

int ParamValues::enumIndex(const std::vector<ParamSpec>& specs, const QString& name) const
{
    for (const ParamSpec& s : specs)
        if (s.name == name)
            return static_cast<int>(s.enumValues.indexOf(values_.value(name).toString()));
    return -1;
}

} // namespace kg
