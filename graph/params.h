// Parameter declarations and values.
//
// A node type declares its parameters (name, type, default, range, unit); the
// document stores values as QVariant; the compiler hands a node its values through
// ParamValues, on the control thread, before the node enters a plan. Nodes copy what
// they need into plain members there: parameters never reach the frame path as Qt
// types.
#pragma once

#include "value_types.h"

#include <QVariant>
#include <QVariantMap>

#include <limits>
#include <optional>
#include <vector>

namespace kg {

enum class ParamType { Bool, Int, Scalar, Enum, String, Vec3 };

QString paramTypeName(ParamType t);

struct ParamSpec {
    QString name;
    ParamType type = ParamType::Scalar;
    QVariant defaultValue;        // Bool: bool, Int: int, Scalar: double, Enum: QString (one of enumValues), String: QString, Vec3: QVariantList of 3 doubles
    double min = -std::numeric_limits<double>::infinity();   // Int, Scalar, and each component of a Vec3
    double max = std::numeric_limits<double>::infinity();
    QString unit;                 // e.g. "m", "s", "Hz", "deg"; empty when unitless
    QStringList enumValues;       // Enum only
    QString description;
    // String only: a file path. A relative path is resolved against the folder of the
    // graph file (GraphDocument::baseDirectory), as a DCC resolves $HIP, so a graph
    // and its takes move together.
    bool isFilePath = false;
    // File parameters only: the shipped file (a path under the examples folder, e.g.
    // "models/three-trackers.json") a node made in the editor starts with, where an
    // empty value would make the node do nothing useful. The value's default stays
    // empty: graph files and the command line mean what they say.
    QString shippedFile;
    // String only: what else the editor offers to fill it in; empty: a plain text
    // field. kDeviceUriHint: a live tracker's source URI (devices/device_uri.h), for
    // which the inspector adds a device picker beside the text.
    QString editorHint;
};

inline constexpr char kDeviceUriHint[] = "device-uri";

// Checks `value` against `spec` and returns it in canonical form (Int as qlonglong,
// Scalar as double, Vec3 as a list of three doubles, Enum as its name). Accepts the
// forms a JSON file or a command line gives (numbers as strings, "x,y,z" for Vec3).
// On failure returns nullopt and sets *error to a reason that names the expected form.
std::optional<QVariant> checkParamValue(const ParamSpec& spec, const QVariant& value, QString* error);

// The one rule of a graph file (what paramToJson writes): a parameter's value has its
// JSON type -- true or false (Bool), a number (Int, Scalar), a string (Enum, String),
// an array of three numbers (Vec3). The text forms checkParamValue also takes
// ("yes", "2.5", "1,2,3") are the command line's (--set) and the editor's text
// fields', never a file's. `fromJson` is QJsonValue::toVariant's form. False with
// *error naming the expected form and the value given (quoted, capped).
bool checkParamJsonType(const ParamSpec& spec, const QVariant& fromJson, QString* error);

QJsonValue paramToJson(const ParamSpec& spec, const QVariant& canonical);

// A file parameter's path as a node opens it: a relative path joined to the graph's
// folder (`baseDirectory`, empty: the working directory, the path left as it is);
// empty, absolute and "memory:" paths unchanged.
QString resolveFilePath(const QString& path, const QString& baseDirectory);

// The values a node instance is configured with: every declared parameter is present
// (defaults filled in by the compiler).
class ParamValues {
public:
    ParamValues() = default;
    explicit ParamValues(QVariantMap values) : values_(std::move(values)) {}

    bool boolean(const QString& name) const { return values_.value(name).toBool(); }
    long long integer(const QString& name) const { return values_.value(name).toLongLong(); }
    double scalar(const QString& name) const { return values_.value(name).toDouble(); }
    QString string(const QString& name) const { return values_.value(name).toString(); }
    Vec3 vec3(const QString& name) const;
    // Index of the enum value in spec.enumValues; -1 when absent.
    int enumIndex(const std::vector<ParamSpec>& specs, const QString& name) const;
    QVariant value(const QString& name) const { return values_.value(name); }
    bool contains(const QString& name) const { return values_.contains(name); }
    const QVariantMap& map() const { return values_; }

private:
    QVariantMap values_;
};

} // namespace kg
