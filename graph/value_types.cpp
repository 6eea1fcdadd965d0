#include "value_types.h"

#include "io/input_bounds.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <deque>
#include <mutex>

namespace kg {

struct TypeTable::Impl {
    mutable std::mutex mutex;
    std::deque<TypeInfo> types;   // deque: entries never move, pointers stay valid
};

TypeTable& TypeTable::instance()
{
    static TypeTable table;
    return table;
}

TypeTable::Impl* TypeTable::impl()
{
    static Impl impl;
    return &impl;
}

TypeId TypeTable::add(const TypeInfo& info)
{
    Impl* d = impl();
    std::lock_guard lock(d->mutex);
    for (const TypeInfo& t : d->types)
        if (t.name == info.name)
            return t.id;
    TypeInfo copy = info;
    copy.id = static_cast<TypeId>(d->types.size());
    d->types.push_back(copy);
    return copy.id;
}

const TypeInfo* TypeTable::find(TypeId id) const
{
    Impl* d = const_cast<TypeTable*>(this)->impl();
    std::lock_guard lock(d->mutex);
    return id < d->types.size() ? &d->types[id] : nullptr;
}

const TypeInfo* TypeTable::find(const QString& name) const
{
    Impl* d = const_cast<TypeTable*>(this)->impl();
    std::lock_guard lock(d->mutex);
    for (const TypeInfo& t : d->types)
        if (t.name == name)
            return &t;
    return nullptr;
}

QStringList TypeTable::names() const
{
    Impl* d = const_cast<TypeTable*>(this)->impl();
    std::lock_guard lock(d->mutex);
    QStringList out;
    for (const TypeInfo& t : d->types)
        out << t.name;
    return out;
}

namespace {

bool readNumbers(const QJsonValue& j, int n, double* out, const char* what, QString* err)
{
    if (!j.isArray() || j.toArray().size() != n) {
        if (err)
            *err = QStringLiteral("expected %1 as an array of %2 numbers").arg(QLatin1String(what)).arg(n);
        return false;
    }
    const QJsonArray a = j.toArray();
    for (int i = 0; i < n; ++i) {
        if (!a[i].isDouble()) {
            if (err)
                *err = QStringLiteral("element %1 of %2 is not a number").arg(i).arg(QLatin1String(what));
            return false;
        }
        out[i] = a[i].toDouble();
    }
    return true;
}

QJsonArray numbers(std::initializer_list<double> values)
{
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

} // namespace

bool ValueTraits<Scalar>::fromJson(const QJsonValue& j, Scalar& v, QString* err)
{
    if (!j.isDouble()) {
        if (err)
            *err = QStringLiteral("expected a number");
        return false;
    }
    v = j.toDouble();
    return true;
}

bool ValueTraits<Vec3>::fromJson(const QJsonValue& j, Vec3& v, QString* err)
{
    double n[3];
    if (!readNumbers(j, 3, n, "a Vec3 [x, y, z]", err))
        return false;
    v = Vec3(n[0], n[1], n[2]);
    return true;
}

QJsonValue ValueTraits<Vec3>::toJson(const Vec3& v) { return numbers({v.x(), v.y(), v.z()}); }

bool ValueTraits<Quat>::fromJson(const QJsonValue& j, Quat& q, QString* err)
{
    double n[4];
    if (!readNumbers(j, 4, n, "a Quat [w, x, y, z]", err))
        return false;
    const Quat read(n[0], n[1], n[2], n[3]);
    // The unit check comes before any normalisation: [2, 0, 0, 0] is not a rotation the
    // program may guess at. Within the tolerance (rounding in a written file) the
    // residual is normalised away; a zero quaternion is refused with the rest.
    const double norm = read.coeffs().norm();
    if (!(std::abs(norm - 1.0) <= io::kUnitQuatTolerance)) {
        if (err)
            *err = QStringLiteral("not a rotation (a quaternion [w, x, y, z] of unit length, within %1; this one's length is %2)")
                       .arg(io::kUnitQuatTolerance)
                       .arg(norm, 0, 'g', 6);
        return false;
    }
    q = read.normalized();
    return true;
}

QJsonValue ValueTraits<Quat>::toJson(const Quat& q) { return numbers({q.w(), q.x(), q.y(), q.z()}); }

void ValueTraits<Transform>::toColumns(const Transform& t, double* out)
{
    ValueTraits<Vec3>::toColumns(t.position, out);
    ValueTraits<Quat>::toColumns(t.rotation, out + 3);
}

bool ValueTraits<Transform>::fromJson(const QJsonValue& j, Transform& t, QString* err)
{
    if (!j.isObject()) {
        if (err)
            *err = QStringLiteral("expected a Transform object {\"position\": [x,y,z], \"rotation\": [w,x,y,z]}");
        return false;
    }
    const QJsonObject o = j.toObject();
    // Both keys are required: a missing one would be a value the program invents.
    // Errors name the member first ("rotation: ..."), so a caller can extend its path.
    for (const char* key : {"position", "rotation"})
        if (!o.contains(QLatin1String(key))) {
            if (err)
                *err = QStringLiteral("%1: missing (a Transform gives \"position\" [x, y, z] and \"rotation\" [w, x, y, z])")
                           .arg(QLatin1String(key));
            return false;
        }
    Transform out;
    QString why;
    if (!ValueTraits<Vec3>::fromJson(o["position"], out.position, &why)) {
        if (err)
            *err = QStringLiteral("position: ") + why;
        return false;
    }
    if (!ValueTraits<Quat>::fromJson(o["rotation"], out.rotation, &why)) {
        if (err)
            *err = QStringLiteral("rotation: ") + why;
        return false;
    }
    t = out;
    return true;
}

QJsonValue ValueTraits<Transform>::toJson(const Transform& t)
{
    return QJsonObject{{"position", ValueTraits<Vec3>::toJson(t.position)},
                       {"rotation", ValueTraits<Quat>::toJson(t.rotation)}};
}

bool ValueTraits<State>::fromJson(const QJsonValue& j, State& s, QString* err)
{
    if (j.isDouble()) {
        s.value = j.toInt();
        s.setLabel("");
        return true;
    }
    if (!j.isObject()) {
        if (err)
            *err = QStringLiteral("expected a State {\"value\": n, \"label\": \"...\"} or a number");
        return false;
    }
    const QJsonObject o = j.toObject();
    s.value = o["value"].toInt();
    s.setLabel(o["label"].toString().toUtf8().constData());
    return true;
}

QJsonValue ValueTraits<State>::toJson(const State& s)
{
    return QJsonObject{{"value", s.value}, {"label", QString::fromUtf8(s.label.data())}};
}

void ValueTraits<TrackerSample>::toColumns(const TrackerSample& s, double* out)
{
    ValueTraits<Transform>::toColumns(s.pose, out);
    out[7] = s.timestamp;
    out[8] = s.valid ? 1.0 : 0.0;
    out[9] = s.quality;
}

bool ValueTraits<TrackerSample>::fromJson(const QJsonValue& j, TrackerSample& s, QString* err)
{
    if (!j.isObject()) {
        if (err)
            *err = QStringLiteral("expected a TrackerSample object {\"pose\": {...}, \"valid\": true}");
        return false;
    }
    const QJsonObject o = j.toObject();
    TrackerSample out;
    if (o.contains("pose") && !ValueTraits<Transform>::fromJson(o["pose"], out.pose, err))
        return false;
    out.timestamp = o["timestamp"].toDouble();
    out.valid = o["valid"].toBool(true);
    out.quality = static_cast<float>(o["quality"].toDouble(1.0));
    s = out;
    return true;
}

QJsonValue ValueTraits<TrackerSample>::toJson(const TrackerSample& s)
{
    return QJsonObject{{"pose", ValueTraits<Transform>::toJson(s.pose)},
                       {"timestamp", s.timestamp},
                       {"valid", s.valid},
                       {"quality", s.quality}};
}

bool ValueTraits<Pose>::fromJson(const QJsonValue& j, Pose& p, QString* err)
{
    if (!j.isArray() || j.toArray().size() > Pose::kMaxJoints) {
        if (err)
            *err = QStringLiteral("expected a Pose as an array of at most %1 transforms").arg(Pose::kMaxJoints);
        return false;
    }
    Pose out;
    const QJsonArray a = j.toArray();
    for (int i = 0; i < a.size(); ++i)
        if (!ValueTraits<Transform>::fromJson(a[i], out.joints[size_t(i)], err))
            return false;
    out.jointCount = static_cast<std::int32_t>(a.size());
    p = out;
    return true;
}

QJsonValue ValueTraits<Pose>::toJson(const Pose& p)
{
    QJsonArray a;
    for (int i = 0; i < p.jointCount; ++i)
        a.append(ValueTraits<Transform>::toJson(p.joints[size_t(i)]));
    return a;
}

} // namespace kg
