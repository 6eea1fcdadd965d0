// Port value types of the engine and the table that describes them.
//
// Every value that travels on a wire is a plain, fixed-size, trivially copyable
// struct: the scheduler copies and stores them without allocating. Units are SI
// (metres, seconds, radians); rotations are unit quaternions (w, x, y, z); the
// world frame is right-handed with y up.
//
// Plugin libraries add types with registerValueType<T>(); built-in types register
// the same way on first use. Thread: registration and lookup by name are
// thread-safe (mutex); they happen at load and compile time, never per frame.
#pragma once

#include <Eigen/Geometry>

#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace kg {

using Scalar = double;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

// A rigid transform: rotation first, then translation (p_ws = R p_ls + t).
struct Transform {
    Vec3 position = Vec3::Zero();
    Quat rotation = Quat::Identity();

    Vec3 apply(const Vec3& p) const { return rotation * p + position; }
    Transform operator*(const Transform& rhs) const
    {
        return {rotation * rhs.position + position, (rotation * rhs.rotation).normalized()};
    }
    Transform inverse() const
    {
        const Quat inv = rotation.conjugate();
        return {inv * -position, inv};
    }
};

// A discrete state (e.g. front / left / right) with a short human-readable label.
// The label is a fixed buffer so the value stays allocation-free on the frame path.
struct State {
    static constexpr std::size_t kLabelCapacity = 24;
    std::int32_t value = 0;
    std::array<char, kLabelCapacity> label{};

    void setLabel(const char* text)
    {
        label.fill('\0');
        if (text)
            std::memcpy(label.data(), text, strnlen(text, kLabelCapacity - 1));   // truncates, stays terminated
    }
};

// One 6DOF tracker reading. timestamp is the device time in seconds; valid is false
// when the device reported no fix (the pose then holds the last good value);
// quality is 0..1 where the device reports one, else 1.
struct TrackerSample {
    Transform pose;
    double timestamp = 0.0;
    float quality = 0.0f;
    bool valid = false;
};

// The skeleton's joint transforms in world space, in the joint order of the skeleton
// definition. Fixed capacity so a Pose never allocates.
struct Pose {
    static constexpr int kMaxJoints = 32;
    std::array<Transform, kMaxJoints> joints{};
    std::int32_t jointCount = 0;
};

using TypeId = std::uint16_t;
inline constexpr TypeId kInvalidType = 0xffff;

// What the engine knows of a value type. Function pointers, no virtuals: the plan
// copies values through `copy` and the probes through `toColumns`.
struct TypeInfo {
    TypeId id = kInvalidType;
    QString name;                 // stable, used in files and messages, e.g. "Vec3"
    std::size_t size = 0;
    std::size_t align = 0;
    void (*construct)(void* dst) = nullptr;            // placement-new the default value
    void (*destroy)(void* dst) = nullptr;
    void (*copy)(void* dst, const void* src) = nullptr;
    QStringList columns;          // CSV column suffixes, e.g. {"x","y","z"}; one entry "" for a single column
    void (*toColumns)(const void* value, double* out) = nullptr;   // writes columns.size() doubles
    // JSON for constants and unconnected-input defaults. fromJson returns false and
    // sets *error on a value of the wrong shape.
    bool (*fromJson)(const QJsonValue& json, void* dst, QString* error) = nullptr;
    QJsonValue (*toJson)(const void* value) = nullptr;
};

// Describes T for the type table. Specialise for each value type.
template <typename T>
struct ValueTraits;

class TypeTable {
public:
    static TypeTable& instance();

    // Adds a type or returns the id of the type already registered under info.name
    // (plugins and the host may both register the same type).
    TypeId add(const TypeInfo& info);
    const TypeInfo* find(TypeId id) const;
    const TypeInfo* find(const QString& name) const;
    QStringList names() const;

private:
    TypeTable() = default;
    struct Impl;
    Impl* impl();
};

template <typename T>
TypeInfo makeTypeInfo()
{
    TypeInfo info;
    info.name = QString::fromLatin1(ValueTraits<T>::name);
    info.size = sizeof(T);
    info.align = alignof(T);
    info.construct = [](void* dst) { new (dst) T(); };
    info.destroy = [](void* dst) { static_cast<T*>(dst)->~T(); };
    info.copy = [](void* dst, const void* src) { *static_cast<T*>(dst) = *static_cast<const T*>(src); };
    info.columns = ValueTraits<T>::columns();
    info.toColumns = [](const void* v, double* out) { ValueTraits<T>::toColumns(*static_cast<const T*>(v), out); };
    info.fromJson = [](const QJsonValue& j, void* dst, QString* err) {
        return ValueTraits<T>::fromJson(j, *static_cast<T*>(dst), err);
    };
    info.toJson = [](const void* v) { return ValueTraits<T>::toJson(*static_cast<const T*>(v)); };
    return info;
}

// The id of T, registering it on first use.
template <typename T>
TypeId typeId()
{
    static const TypeId id = TypeTable::instance().add(makeTypeInfo<T>());
    return id;
}

template <typename T>
TypeId registerValueType() { return typeId<T>(); }

// ---- built-in traits ------------------------------------------------------------

template <>
struct ValueTraits<Scalar> {
    static constexpr const char* name = "Scalar";
    static QStringList columns() { return {QString()}; }
    static void toColumns(const Scalar& v, double* out) { out[0] = v; }
    static bool fromJson(const QJsonValue& j, Scalar& v, QString* err);
    static QJsonValue toJson(const Scalar& v) { return v; }
};

template <>
struct ValueTraits<Vec3> {
    static constexpr const char* name = "Vec3";
    static QStringList columns() { return {"x", "y", "z"}; }
    static void toColumns(const Vec3& v, double* out) { out[0] = v.x(); out[1] = v.y(); out[2] = v.z(); }
    static bool fromJson(const QJsonValue& j, Vec3& v, QString* err);
    static QJsonValue toJson(const Vec3& v);
};

template <>
struct ValueTraits<Quat> {
    static constexpr const char* name = "Quat";
    static QStringList columns() { return {"w", "x", "y", "z"}; }
    static void toColumns(const Quat& q, double* out) { out[0] = q.w(); out[1] = q.x(); out[2] = q.y(); out[3] = q.z(); }
    static bool fromJson(const QJsonValue& j, Quat& q, QString* err);
    static QJsonValue toJson(const Quat& q);
};

template <>
struct ValueTraits<Transform> {
    static constexpr const char* name = "Transform";
    static QStringList columns() { return {"px", "py", "pz", "qw", "qx", "qy", "qz"}; }
    static void toColumns(const Transform& t, double* out);
    static bool fromJson(const QJsonValue& j, Transform& t, QString* err);
    static QJsonValue toJson(const Transform& t);
};

template <>
struct ValueTraits<State> {
    static constexpr const char* name = "State";
    static QStringList columns() { return {QString()}; }
    static void toColumns(const State& s, double* out) { out[0] = s.value; }
    static bool fromJson(const QJsonValue& j, State& s, QString* err);
    static QJsonValue toJson(const State& s);
};

template <>
struct ValueTraits<TrackerSample> {
    static constexpr const char* name = "TrackerSample";
    static QStringList columns() { return {"px", "py", "pz", "qw", "qx", "qy", "qz", "t", "valid", "quality"}; }
    static void toColumns(const TrackerSample& s, double* out);
    static bool fromJson(const QJsonValue& j, TrackerSample& s, QString* err);
    static QJsonValue toJson(const TrackerSample& s);
};

template <>
struct ValueTraits<Pose> {
    static constexpr const char* name = "Pose";
    // Probing a whole pose writes the joint count; tap a joint through a node instead.
    static QStringList columns() { return {"joints"}; }
    static void toColumns(const Pose& p, double* out) { out[0] = p.jointCount; }
    static bool fromJson(const QJsonValue& j, Pose& p, QString* err);
    static QJsonValue toJson(const Pose& p);
};

} // namespace kg
