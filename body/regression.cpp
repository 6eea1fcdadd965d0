#include "regression.h"

#include "euler.h"
#include "graph/json_file.h"
#include "io/bounded_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace kg::body {

namespace {
const char* kTrackers[] = {"shoulder", "waist", "tool"};
const char* kChannels[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
const char* kTravel[] = {"any", "toward_side", "toward_front"};

double wrapDeg(double a) { return std::remainder(a, 360.0); }

// The labels of the state machines a set's cases select on: body.yaw_state's
// (nodes/body/yaw_state_node.cpp) and body.swing_phase's (swing_phase.h).
const char* kStates[] = {"front", "left", "right", "backswing", "downswing"};

bool isKnownState(const QString& s)
{
    for (const char* k : kStates)
        if (s == QLatin1String(k))
            return true;
    return false;
}

QString knownStates()
{
    QStringList names;
    for (const char* k : kStates)
        names << QLatin1String(k);
    return names.join(QLatin1String(", "));
}

// The plausible range of each variable, either origin: translations within a capture
// volume (+-3 m), rotations a full turn (+-180 deg). A formula whose UA leaves
// +-kMaxSwivelDeg (or is not finite) anywhere in it is broken, not fitted.
constexpr double kTranslationRange = 3.0;    // m
constexpr double kRotationRange = 180.0;     // deg
constexpr double kMaxSwivelDeg = 1e6;        // about 2,800 turns: far beyond any fit's extrapolation

double rangeOf(const Variable& v)
{
    return int(v.channel) >= int(Channel::Rx) ? kRotationRange : kTranslationRange;
}

// Evaluates `f` over its variables' plausible ranges (a polynomial at 401 points;
// a linear formula at its exact extreme, the box's corner). Empty when plausible,
// else the reason.
QString implausibleSwivel(const Formula& f)
{
    auto bad = [](double ua) { return !std::isfinite(ua) || std::abs(ua) > kMaxSwivelDeg; };
    auto describe = [](double ua, const QString& where) {
        return std::isfinite(ua)
                   ? QStringLiteral("UA reaches %1 deg at %2 (more than %3 deg: the coefficients are broken)")
                         .arg(ua, 0, 'g', 4).arg(where).arg(kMaxSwivelDeg, 0, 'g', 3)
                   : QStringLiteral("UA is not finite at %1 (the coefficients overflow)").arg(where);
    };
    if (f.kind == Formula::Kind::Polynomial) {
        const double r = rangeOf(f.inputs[0]);
        ChannelValues x;
        for (int k = 0; k <= 400; ++k) {
            const double v = -r + 2.0 * r * k / 400.0;
            x.v[size_t(f.inputs[0].tracker)][size_t(f.inputs[0].channel)] = v;
            const double ua = f.evaluate(x);
            if (bad(ua))
                return describe(ua, QStringLiteral("%1 = %2").arg(f.inputs[0].name()).arg(v));
        }
        return {};
    }
    double reach = std::abs(f.coefficients[0]);
    for (size_t i = 0; i < f.inputs.size(); ++i)
        reach += std::abs(f.coefficients[i + 1]) * rangeOf(f.inputs[i]);
    return bad(reach) ? describe(reach, QStringLiteral("a corner of the variables' range")) : QString();
}

const char* jsonTypeName(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "bool";
    case QJsonValue::Double: return "number";
    case QJsonValue::String: return "string";
    case QJsonValue::Array: return "array";
    case QJsonValue::Object: return "object";
    case QJsonValue::Undefined: break;
    }
    return "undefined";
}

} // namespace

const char* travelName(Travel t) { return kTravel[int(t)]; }

QString Variable::name() const
{
    return QStringLiteral("%1.%2").arg(QLatin1String(kTrackers[int(tracker)]), QLatin1String(kChannels[int(channel)]));
}

bool Variable::parse(const QString& text, Variable* out)
{
    const QStringList parts = text.trimmed().toLower().split('.');
    if (parts.size() != 2)
        return false;
    int t = -1, c = -1;
    for (int i = 0; i < kTrackerCount; ++i)
        if (parts[0] == QLatin1String(kTrackers[i]))
            t = i;
    for (int i = 0; i < kChannelCount; ++i)
        if (parts[1] == QLatin1String(kChannels[i]))
            c = i;
    if (t < 0 || c < 0)
        return false;
    *out = Variable{Tracker(t), Channel(c)};
    return true;
}

ChannelValues ChannelValues::mirrored() const
{
    ChannelValues m = *this;
    for (auto& t : m.v) {
        t[size_t(Channel::Tx)] = -t[size_t(Channel::Tx)];
        t[size_t(Channel::Ry)] = -t[size_t(Channel::Ry)];
        t[size_t(Channel::Rz)] = -t[size_t(Channel::Rz)];
    }
    return m;
}

ChannelValues channelsOf(const std::array<Transform, kTrackerCount>& segments,
                         const std::array<Transform, kTrackerCount>* calibration)
{
    constexpr double toDeg = 180.0 / M_PI;
    ChannelValues out;
    for (int t = 0; t < kTrackerCount; ++t) {
        const Transform& s = segments[size_t(t)];
        const EulerYXZ e = eulerYXZFromQuat(s.rotation);
        auto& v = out.v[size_t(t)];
        v = {s.position.x(), s.position.y(), s.position.z(), e.rx * toDeg, e.ry * toDeg, e.rz * toDeg};
        if (calibration) {
            const Transform& c = (*calibration)[size_t(t)];
            const EulerYXZ e0 = eulerYXZFromQuat(c.rotation);
            v[0] -= c.position.x();
            v[1] -= c.position.y();
            v[2] -= c.position.z();
            v[3] = wrapDeg(v[3] - e0.rx * toDeg);
            v[4] = wrapDeg(v[4] - e0.ry * toDeg);
            v[5] = wrapDeg(v[5] - e0.rz * toDeg);
        }
    }
    return out;
}

ChannelValues relativeChannels(const ChannelValues& absolute, const ChannelValues& calibrationAbsolute)
{
    ChannelValues out = absolute;
    for (int t = 0; t < kTrackerCount; ++t)
        for (int c = 0; c < kChannelCount; ++c) {
            double& v = out.v[size_t(t)][size_t(c)];
            v -= calibrationAbsolute.v[size_t(t)][size_t(c)];
            if (c >= int(Channel::Rx))
                v = wrapDeg(v);
        }
    return out;
}

double Formula::evaluate(const ChannelValues& x) const
{
    if (coefficients.empty() || inputs.empty())
        return 0.0;
    if (kind == Kind::Polynomial) {
        const double v = x.get(inputs[0]);
        double y = 0.0;
        for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it)   // Horner
            y = y * v + *it;
        return y;
    }
    double y = coefficients[0];
    for (size_t i = 0; i < inputs.size() && i + 1 < coefficients.size(); ++i)
        y += coefficients[i + 1] * x.get(inputs[i]);
    return y;
}

QJsonObject Formula::toJson() const
{
    QJsonArray in, co;
    for (const Variable& v : inputs)
        in.append(v.name());
    for (double c : coefficients)
        co.append(c);
    QJsonObject o{{"kind", kind == Kind::Polynomial ? "polynomial" : "linear"}, {"coefficients", co}};
    if (kind == Kind::Polynomial)
        o["x"] = inputs.empty() ? QString() : inputs[0].name();
    else
        o["x"] = in;
    if (r2 >= 0)
        o["r2"] = r2;
    return o;
}

bool Formula::fromJson(const QJsonObject& o, Formula* out, QString* error)
{
    Formula f;
    const QString kind = o.value("kind").toString("polynomial");
    if (kind != "polynomial" && kind != "linear") {
        *error = QStringLiteral(".kind: expected \"polynomial\" or \"linear\"");
        return false;
    }
    f.kind = kind == "polynomial" ? Kind::Polynomial : Kind::Linear;
    QStringList names;
    if (f.kind == Kind::Polynomial) {
        if (!o.value("x").isString()) {
            *error = QStringLiteral(".x: expected one variable such as \"waist.ty\"");
            return false;
        }
        names << o.value("x").toString();
    } else {
        for (const QJsonValue& v : o.value("x").toArray())
            names << v.toString();
        if (names.isEmpty()) {
            *error = QStringLiteral(".x: expected an array of variables");
            return false;
        }
    }
    for (const QString& n : names) {
        Variable v;
        if (!Variable::parse(n, &v)) {
            *error = QStringLiteral(".x: '%1' is not a variable (shoulder|waist|tool).(tx|ty|tz|rx|ry|rz)").arg(io::quoteInput(n));
            return false;
        }
        f.inputs.push_back(v);
    }
    const QJsonArray co = o.value("coefficients").toArray();
    if (co.isEmpty()) {
        *error = QStringLiteral(".coefficients: expected an array of numbers");
        return false;
    }
    for (int i = 0; i < co.size(); ++i) {
        if (!co[i].isDouble() || !std::isfinite(co[i].toDouble())) {
            *error = QStringLiteral(".coefficients[%1]: expected a finite number").arg(i);
            return false;
        }
        f.coefficients.push_back(co[i].toDouble());
    }
    if (f.kind == Kind::Linear && f.coefficients.size() != f.inputs.size() + 1) {
        *error = QStringLiteral(".coefficients: a linear formula needs an intercept and one coefficient per variable (%1)")
                     .arg(f.inputs.size() + 1);
        return false;
    }
    // R² is bounded by its meaning: absent (unknown), or a number from 0 to 1.
    if (o.contains("r2")) {
        const QJsonValue r2 = o.value("r2");
        if (!r2.isDouble() || !(r2.toDouble() >= 0.0 && r2.toDouble() <= 1.0)) {
            *error = QStringLiteral(".r2: expected R² as a number from 0 to 1 (or no \"r2\"), not %1")
                         .arg(r2.isDouble() ? QString::number(r2.toDouble(), 'g', 6) : QStringLiteral("a %1").arg(jsonTypeName(r2)));
            return false;
        }
    }
    f.r2 = o.value("r2").toDouble(-1.0);
    *out = f;
    return true;
}

QString mirrorState(const QString& s)
{
    if (s == QLatin1String("left"))
        return QStringLiteral("right");
    if (s == QLatin1String("right"))
        return QStringLiteral("left");
    return s;
}

bool RegressionSet::hasFormula(Limb limb) const
{
    const Group group = isArm(limb) ? Group::Upper : Group::Lower;
    const int side = int(sideOf(limb));
    for (const RegressionCase& c : cases)
        if (c.group == group && (c.limb[size_t(side)] || (mirror && side == int(Side::Right) && c.limb[size_t(Side::Left)])))
            return true;
    return false;
}

const Formula* RegressionSet::find(Limb limb, const QString& state, Travel travel, bool* mirrored) const
{
    const Group group = isArm(limb) ? Group::Upper : Group::Lower;
    const int side = int(sideOf(limb));
    auto lookup = [&](const QString& st, int s) -> const Formula* {
        for (Travel t : {travel, Travel::Any})
            for (const RegressionCase& c : cases)
                if (c.group == group && c.state == st && c.travel == t && c.limb[size_t(s)])
                    return &*c.limb[size_t(s)];
        return nullptr;
    };
    if (const Formula* f = lookup(state, side)) {
        *mirrored = false;
        return f;
    }
    if (mirror && side == int(Side::Right))
        if (const Formula* f = lookup(mirrorState(state), int(Side::Left))) {
            *mirrored = true;
            return f;
        }
    return nullptr;
}

QJsonObject RegressionSet::toJson() const
{
    QJsonArray cs;
    for (const RegressionCase& c : cases) {
        QJsonObject o{{"group", c.group == Group::Upper ? "upper" : "lower"},
                      {"state", c.state},
                      {"travel", travelName(c.travel)}};
        if (!c.motion.isEmpty())
            o["motion"] = c.motion;
        if (c.limb[0])
            o["left"] = c.limb[0]->toJson();
        if (c.limb[1])
            o["right"] = c.limb[1]->toJson();
        cs.append(o);
    }
    return QJsonObject{{"format", "kinegraph-regressions"}, {"version", 1}, {"sport", sport}, {"origin", origin},
                       {"mirror", mirror}, {"units", QJsonObject{{"translation", "m"}, {"rotation", "deg"}, {"ua", "deg"}}},
                       {"note", note}, {"cases", cs}};
}

bool RegressionSet::fromJson(const QJsonObject& o, RegressionSet* out, QString* error)
{
    auto fail = [&](const QString& path, const QString& why) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (o.value("format").toString() != "kinegraph-regressions")
        return fail("$.format", "expected \"kinegraph-regressions\"");
    const QJsonValue version = o.value("version");
    if (!version.isDouble())
        return fail("$.version", version.isUndefined() ? QStringLiteral("missing (this build reads version 1)")
                                                       : QStringLiteral("must be a number (1), not %1")
                                                             .arg(version.isString() ? QStringLiteral("the string \"%1\"")
                                                                                            .arg(io::quoteInput(version.toString()))
                                                                                     : QStringLiteral("a JSON %1").arg(jsonTypeName(version))));
    if (version.toDouble() != 1.0)
        return fail("$.version", QStringLiteral("this build reads version 1, the file says %1").arg(version.toDouble()));
    for (const char* key : {"sport", "origin", "note"})
        if (o.contains(key) && !o.value(key).isString())
            return fail(QStringLiteral("$.%1").arg(QLatin1String(key)), QStringLiteral("expected a string"));
    if (o.contains("mirror") && !o.value("mirror").isBool())
        return fail("$.mirror", QStringLiteral("expected true or false"));
    RegressionSet s;
    s.sport = o.value("sport").toString();
    s.origin = o.value("origin").toString("calibration");
    if (s.origin != "calibration" && s.origin != "absolute")
        return fail("$.origin", "expected \"calibration\" or \"absolute\"");
    s.mirror = o.value("mirror").toBool(true);
    s.note = o.value("note").toString();
    if (!o.value("cases").isArray())
        return fail("$.cases", o.contains("cases") ? QStringLiteral("expected an array of cases")
                                                   : QStringLiteral("missing: a set needs its cases (without one, every swivel would be 0)"));
    const QJsonArray cs = o.value("cases").toArray();
    if (cs.isEmpty())
        return fail("$.cases", QStringLiteral("no cases: a set needs at least one (without one, every swivel would be 0)"));
    for (int i = 0; i < cs.size(); ++i) {
        const QString path = QStringLiteral("$.cases[%1]").arg(i);
        if (!cs[i].isObject())
            return fail(path, QStringLiteral("expected a case object {\"group\", \"state\", \"left\"/\"right\"}"));
        const QJsonObject c = cs[i].toObject();
        RegressionCase rc;
        const QString group = c.value("group").toString();
        if (group != "upper" && group != "lower")
            return fail(path + ".group", QStringLiteral("expected \"upper\" or \"lower\""));
        rc.group = group == "upper" ? Group::Upper : Group::Lower;
        rc.state = c.value("state").toString();
        if (rc.state.isEmpty())
            return fail(path + ".state", QStringLiteral("expected a state label (%1)").arg(knownStates()));
        if (!isKnownState(rc.state))
            return fail(path + ".state", QStringLiteral("unknown state \"%1\" (known: %2)").arg(io::quoteInput(rc.state), knownStates()));
        const QString travel = c.value("travel").toString("any");
        int t = -1;
        for (int k = 0; k < 3; ++k)
            if (travel == QLatin1String(kTravel[k]))
                t = k;
        if (t < 0)
            return fail(path + ".travel", "expected any, toward_side or toward_front");
        rc.travel = Travel(t);
        rc.motion = c.value("motion").toString();
        for (int side = 0; side < 2; ++side) {
            const char* key = side == 0 ? "left" : "right";
            if (!c.contains(key))
                continue;
            Formula f;
            QString why;
            if (!c.value(key).isObject())
                return fail(path + "." + key, QStringLiteral("expected a formula object {\"kind\", \"x\", \"coefficients\"}"));
            if (!Formula::fromJson(c.value(key).toObject(), &f, &why))
                return fail(path + "." + key + why.section(':', 0, 0), why.section(':', 1).trimmed());
            if (const QString implausible = implausibleSwivel(f); !implausible.isEmpty())
                return fail(path + "." + key + ".coefficients", implausible);
            rc.limb[size_t(side)] = f;
        }
        if (!rc.limb[0] && !rc.limb[1])
            return fail(path, "a case needs a \"left\" or \"right\" formula");
        // A case given twice: which formula runs would be the reader's choice.
        for (std::size_t j = 0; j < s.cases.size(); ++j) {
            const RegressionCase& e = s.cases[j];
            if (e.group != rc.group || e.state != rc.state || e.travel != rc.travel)
                continue;
            for (int side = 0; side < 2; ++side)
                if (e.limb[size_t(side)] && rc.limb[size_t(side)])
                    return fail(path, QStringLiteral("the %1 formula of this case (%2, %3, travel %4) is already given by "
                                                     "$.cases[%5]; a set gives each case once")
                                          .arg(side == 0 ? "left" : "right", group, rc.state, travel)
                                          .arg(j));
        }
        s.cases.push_back(rc);
    }
    *out = s;
    return true;
}

bool RegressionSet::load(const QString& path, RegressionSet* out, QString* error)
{
    QJsonDocument doc;
    if (!readJsonFile(path, &doc, error))
        return false;
    QString why;
    if (!fromJson(doc.object(), out, &why)) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    return true;
}

bool RegressionSet::save(const QString& path, QString* error) const
{
    // Nothing is written that the reader would refuse (a case twice, an R² out of
    // bounds): the file stays as it was and the reason names the place.
    RegressionSet check;
    QString why;
    if (!fromJson(toJson(), &check, &why)) {
        *error = QStringLiteral("%1: not written: the set would not load: %2").arg(path, why);
        return false;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(toJson()).toJson()) < 0 || !f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

RegressionSet paperTable3()
{
    auto poly = [](Tracker t, Channel c, std::vector<double> descending, double r2) {
        Formula f;
        f.kind = Formula::Kind::Polynomial;
        f.inputs = {Variable{t, c}};
        f.coefficients.assign(descending.rbegin(), descending.rend());
        f.r2 = r2;
        return f;
    };
    auto leftOnly = [](Group g, const char* state, Travel travel, const char* motion, Formula f) {
        RegressionCase c;
        c.group = g;
        c.state = state;
        c.travel = travel;
        c.motion = motion;
        c.limb[0] = f;
        return c;
    };
    RegressionSet s;
    s.sport = "sword";   // chudan-jodan, chudan-waki: kendo
    s.origin = "calibration";
    s.mirror = true;
    s.note = "Kawasaki, Kitamura, Kishino (IPSJ 2004) Table 3, left-limb UA in degrees, one subject and rig. The paper "
             "states neither the units nor the origin of x: assumed here Ty in metres and Ry in degrees, both relative "
             "to the calibration pose. Right limbs mirror the left. Fit your own set for real use.";
    using G = Group;
    using T = Tracker;
    using C = Channel;
    s.cases = {
        leftOnly(G::Lower, "front", Travel::Any, "squat", poly(T::Waist, C::Ty, {-10.412, -65.179, -54.439}, 0.872)),
        leftOnly(G::Lower, "left", Travel::Any, "waist rotation, left turn", poly(T::Waist, C::Ry, {-0.7684, -63.658}, 0.9726)),
        leftOnly(G::Lower, "right", Travel::Any, "waist rotation, right turn",
                 poly(T::Waist, C::Ry, {-0.0047, 0.5727, -95.569}, 0.9699)),
        leftOnly(G::Upper, "front", Travel::Any, "chudan-jodan",
                 poly(T::Tool, C::Ty, {-4.1574, -35.239, -65.317, 49.134}, 0.9686)),
        leftOnly(G::Upper, "right", Travel::TowardSide, "chudan-waki, right turn, front to side",
                 poly(T::Shoulder, C::Ry, {-0.0235, 3.346, -2.8933}, 0.9124)),
        leftOnly(G::Upper, "left", Travel::TowardFront, "chudan-waki, left turn, side to front",
                 poly(T::Shoulder, C::Ry, {0.0316, 1.6472, 26.664}, 0.8478)),
        leftOnly(G::Upper, "left", Travel::TowardSide, "chudan-waki, left turn, front to side",
                 poly(T::Shoulder, C::Ry, {-0.0233, -2.9061, 34.779}, 0.8844)),
        leftOnly(G::Upper, "right", Travel::TowardFront, "chudan-waki, right turn, side to front",
                 poly(T::Shoulder, C::Ry, {0.0192, 0.1673, 13.929}, 0.8692)),
    };
    return s;
}

} // namespace kg::body
