// Swivel regressions (METHOD.md §4-5): formulas that predict a limb's UA (degrees)
// from tracker channels, grouped into a RegressionSet per sport.
//
// Variables are the paper's Tx, Ty, Tz (metres) and Rx, Ry, Rz (degrees, Euler YXZ
// of body/euler.h) of the shoulder, waist and tool trackers' segments, either
// absolute or relative to the calibration pose (RegressionSet::origin): relative =
// current value minus calibration value, angles wrapped to (-180, 180].
//
// A case selects formulas by body group (upper: arms, lower: legs), state label
// ("front", "left", "right", "backswing", "downswing", ...) and direction of travel
// (any, toward_side, toward_front). With mirror = true a missing right-limb formula
// is the left-limb formula of the mirrored case (state left <-> right) evaluated on
// mirrored variables (Tx, Ry, Rz negated). UA is outward-positive on both sides
// (swivel.h), so the mirrored value is used as it is.
// Thread: immutable after load; evaluate() is allocation-free, any thread.
#pragma once

#include "skeleton.h"

#include <QJsonObject>

#include <array>
#include <optional>
#include <vector>

namespace kg::body {

enum class Tracker { Shoulder = 0, Waist, Tool };
enum class Channel { Tx = 0, Ty, Tz, Rx, Ry, Rz };
inline constexpr int kTrackerCount = 3;
inline constexpr int kChannelCount = 6;

struct Variable {
    Tracker tracker = Tracker::Waist;
    Channel channel = Channel::Ty;
    QString name() const;                       // "waist.ty"
    static bool parse(const QString& text, Variable* out);
};

// Values of every channel of every tracker for one frame.
struct ChannelValues {
    std::array<std::array<double, kChannelCount>, kTrackerCount> v{};
    double get(const Variable& var) const { return v[size_t(var.tracker)][size_t(var.channel)]; }
    ChannelValues mirrored() const;             // Tx, Ry, Rz negated
};

// Computes the channels of the three segment transforms (world), relative to
// `calibration` when given.
ChannelValues channelsOf(const std::array<Transform, kTrackerCount>& segments,
                         const std::array<Transform, kTrackerCount>* calibration);
// Absolute channels made relative to the calibration pose's absolute channels: the
// same result as channelsOf(segments, &calibration), without recomputing the
// calibration's Euler angles every frame.
ChannelValues relativeChannels(const ChannelValues& absolute, const ChannelValues& calibrationAbsolute);

struct Formula {
    enum class Kind { Polynomial, Linear };
    Kind kind = Kind::Polynomial;
    std::vector<Variable> inputs;               // Polynomial: exactly one
    std::vector<double> coefficients;           // Polynomial: c0, c1, ... (ascending); Linear: c0, then one per input
    double r2 = -1.0;                           // as fitted; -1 when unknown
    double evaluate(const ChannelValues& x) const;
    QJsonObject toJson() const;
    static bool fromJson(const QJsonObject& o, Formula* out, QString* error);   // error without the path prefix
};

enum class Group { Upper = 0, Lower };
enum class Travel { Any = 0, TowardSide, TowardFront };
const char* travelName(Travel t);

struct RegressionCase {
    Group group = Group::Upper;
    QString state;
    Travel travel = Travel::Any;
    QString motion;                               // what it was fitted on, e.g. "chudan-jodan"
    std::array<std::optional<Formula>, 2> limb;   // [left, right] limb of the group
};

struct RegressionSet {
    QString sport;
    QString origin = "calibration";             // "calibration" or "absolute"
    bool mirror = true;
    QString note;                               // provenance and unit assumptions
    std::vector<RegressionCase> cases;

    // The formula for `limb` in `state` moving `travel`; falls back to Travel::Any,
    // then to the mirrored left formula. *mirrored says whether to mirror the inputs.
    const Formula* find(Limb limb, const QString& state, Travel travel, bool* mirrored) const;
    // Whether find() gives `limb` a formula in any state and travel (its own side's,
    // or with mirror the left formula for a right limb).
    bool hasFormula(Limb limb) const;

    QJsonObject toJson() const;
    // Errors name the JSON path ("$.cases[3].left.coefficients").
    static bool fromJson(const QJsonObject& o, RegressionSet* out, QString* error);
    static bool load(const QString& path, RegressionSet* out, QString* error);   // error starts with the path
    bool save(const QString& path, QString* error) const;                        // atomic
};

// "left" <-> "right"; any other state label as it is (the mirror of a case's state).
QString mirrorState(const QString& state);

// The paper's Table 3 as a set (see its note for the unit assumption).
RegressionSet paperTable3();

} // namespace kg::body
