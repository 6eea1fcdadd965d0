#include "asf_reader.h"

#include "text_scan.h"

#include "io/input_bounds.h"

#include <cmath>
#include <numbers>

namespace kg::mocap {

namespace {

using scan::qs;
using scan::quoted;
using scan::ScanError;

// :units length, file units per inch: 1e-4 .. 1e4 (one unit from 254 m down to 2.54 um).
constexpr double kMinLengthUnit = 1e-4;
constexpr double kMaxLengthUnit = 1e4;

QByteArray lower(std::string_view s)
{
    return QByteArray(s.data(), qsizetype(s.size())).toLower();
}

// "XYZ" -> {0, 1, 2}; any permutation of x, y, z in any case.
std::optional<std::array<int, 3>> axisOrderFrom(std::string_view token)
{
    if (token.size() != 3)
        return std::nullopt;
    std::array<int, 3> order{};
    bool seen[3] = {false, false, false};
    for (int i = 0; i < 3; ++i) {
        const char c = char(token[std::size_t(i)] | 0x20);
        if (c < 'x' || c > 'z' || seen[c - 'x'])
            return std::nullopt;
        seen[c - 'x'] = true;
        order[std::size_t(i)] = c - 'x';
    }
    return order;
}

// rx ry rz tx ty tz (ASF dof, AMC root order TX ... RZ), any case.
std::optional<Channel> dofChannel(std::string_view token)
{
    if (token.size() != 2)
        return std::nullopt;
    const char kind = char(token[0] | 0x20), axis = char(token[1] | 0x20);
    if (axis < 'x' || axis > 'z')
        return std::nullopt;
    if (kind == 'r')
        return rotationChannel(axis - 'x');
    if (kind == 't')
        return positionChannel(axis - 'x');
    return std::nullopt;
}

// A limit value: a number or +-inf.
std::optional<double> limitValue(std::string_view t)
{
    const QByteArray l = lower(t);
    if (l == "inf" || l == "+inf")
        return INFINITY;
    if (l == "-inf")
        return -INFINITY;
    return scan::parseDouble(t);
}

Quat fixedAxesRotation(const Vec3& degrees, const std::array<int, 3>& order)
{
    const int axes[3] = {order[0], order[1], order[2]};
    const double angles[3] = {degrees[order[0]], degrees[order[1]], degrees[order[2]]};
    return composeRotations(axes, angles, EulerConvention::ExtrinsicAsListed);
}

class AsfParser {
public:
    AsfParser(const std::vector<std::string_view>& lines, AsfSkeleton& s) : lines_(lines), s_(s) {}

    void run()
    {
        bool sawRoot = false, sawBones = false, sawHierarchy = false;
        while (nextLine()) {
            const std::string_view head = tok_[0];
            if (head.front() != ':')
                fail(QStringLiteral("expected a section keyword (':units', ':root', ':bonedata', ...), found %1").arg(quoted(head)));
            const QByteArray key = lower(head);
            if (key == ":version") {
                continue;
            } else if (key == ":name") {
                QStringList parts;
                for (std::size_t i = 1; i < tok_.size(); ++i)
                    parts << qs(tok_[i]);
                s_.name = parts.join(QLatin1Char(' '));
            } else if (key == ":units") {
                parseUnits();
            } else if (key == ":documentation") {
                skipSection();
            } else if (key == ":root") {
                sawRoot = true;
                parseRoot();
            } else if (key == ":bonedata") {
                sawBones = true;
                parseBones();
            } else if (key == ":hierarchy") {
                sawHierarchy = true;
                parseHierarchy();
            } else {
                s_.notes << QStringLiteral("section %1 (line %2) skipped").arg(qs(head)).arg(line_);
                skipSection();
            }
        }
        const int end = scan::endLine(lines_);
        if (!sawRoot)
            fail(QStringLiteral("no :root section"), end);
        if (!sawBones)
            fail(QStringLiteral("no :bonedata section"), end);
        if (!sawHierarchy && !s_.bones.empty())
            fail(QStringLiteral("no :hierarchy section"), end);
        for (const AsfBone& b : s_.bones)
            if (b.parent == -2)
                fail(QStringLiteral("bone %1 (begun on line %2) is not in the :hierarchy").arg(scan::quotedName(b.name)).arg(b.line), end);
        if (!s_.anglesInDegrees)
            toDegrees();
    }

private:
    [[noreturn]] void fail(const QString& message, int line = -1) const
    {
        throw ScanError{line < 0 ? line_ : line, message};
    }

    // Loads the next line with tokens (comments stripped); false at the end.
    bool nextLine()
    {
        while (next_ < lines_.size()) {
            std::string_view l = lines_[next_++];
            const std::size_t hash = l.find('#');
            if (hash != std::string_view::npos)
                l = l.substr(0, hash);
            scan::splitTokens(l, tok_, "(),");
            line_ = int(next_);
            if (!tok_.empty())
                return true;
        }
        tok_.clear();
        line_ = scan::endLine(lines_);
        return false;
    }
    // Makes the current line the next one read again.
    void unread() { next_ = std::size_t(line_ - 1); }
    bool atSection() const { return !tok_.empty() && tok_[0].front() == ':'; }

    void skipSection()
    {
        while (nextLine())
            if (atSection()) {
                unread();
                return;
            }
    }

    double number(std::size_t i, const QString& what) const
    {
        if (i >= tok_.size())
            fail(QStringLiteral("expected %1, found end of line").arg(what));
        const std::optional<double> v = scan::parseDouble(tok_[i]);
        if (!v)
            fail(QStringLiteral("expected %1, found %2").arg(what, quoted(tok_[i])));
        return *v;
    }
    // A number of the current line held to a bound of io/input_bounds.h.
    double bounded(std::size_t i, const QString& what, bool angle) const
    {
        const double v = number(i, what);
        if (std::abs(v) > (angle ? io::kMaxAbsAngleDeg : io::kMaxAbsFileLength))
            fail(QStringLiteral("%1 is beyond %2 (%3)").arg(quoted(tok_[i]), scan::boundText(angle, !s_.anglesInDegrees), what));
        return v;
    }
    Vec3 vec3(const QString& what, bool angle) const
    {
        Vec3 v;
        for (int i = 0; i < 3; ++i)
            v[i] = bounded(std::size_t(i) + 1, QStringLiteral("3 numbers after %1").arg(what), angle);
        endOfLine(4);
        return v;
    }
    void endOfLine(std::size_t i) const
    {
        if (i < tok_.size())
            fail(QStringLiteral("expected the end of the line, found %1").arg(quoted(tok_[i])));
    }
    std::array<int, 3> order(std::size_t i, const QString& what) const
    {
        const std::string_view t = i < tok_.size() ? tok_[i] : std::string_view();
        const std::optional<std::array<int, 3>> o = axisOrderFrom(t);
        if (!o)
            fail(QStringLiteral("expected %1 (a rotation order such as XYZ), found %2").arg(what, quoted(t)));
        return *o;
    }

    void parseUnits()
    {
        while (nextLine()) {
            if (atSection()) {
                unread();
                return;
            }
            const QByteArray key = lower(tok_[0]);
            if (key == "mass") {
                s_.massUnit = number(1, QStringLiteral("the mass unit"));
            } else if (key == "length") {
                s_.lengthUnit = number(1, QStringLiteral("the length unit (file units per inch)"));
                if (!(s_.lengthUnit >= kMinLengthUnit && s_.lengthUnit <= kMaxLengthUnit))
                    fail(QStringLiteral("the length unit (file units per inch) must be %1 to %2, found %3")
                             .arg(kMinLengthUnit).arg(kMaxLengthUnit).arg(quoted(tok_[1])));
            } else if (key == "angle") {
                const QByteArray unit = tok_.size() > 1 ? lower(tok_[1]) : QByteArray();
                if (unit == "deg" || unit == "degrees")
                    s_.anglesInDegrees = true;
                else if (unit == "rad" || unit == "radians")
                    s_.anglesInDegrees = false;
                else
                    fail(QStringLiteral("expected 'deg' or 'rad' after angle, found %1")
                             .arg(quoted(tok_.size() > 1 ? tok_[1] : std::string_view())));
            } else {
                s_.notes << QStringLiteral("unit %1 (line %2) ignored").arg(quoted(tok_[0])).arg(line_);
                continue;
            }
            endOfLine(2);
        }
    }

    // The root's AMC values are its position and rotation: an order that leaves one
    // out (or no order) is this file's fault, said here, not blamed on every AMC line.
    void parseRoot()
    {
        const int start = line_;
        int orderLine = -1;
        auto checkOrder = [&] {
            if (orderLine < 0)
                fail(QStringLiteral(":root has no order line (TX TY TZ RX RY RZ, the AMC root values)"), start);
            if (s_.rootOrder.size() != 6)
                fail(QStringLiteral("the root order lists %1 of TX TY TZ RX RY RZ: the root needs its position and "
                                    "rotation, each channel once")
                         .arg(s_.rootOrder.size()),
                     orderLine);
        };
        while (nextLine()) {
            if (atSection()) {
                unread();
                checkOrder();
                return;
            }
            const QByteArray key = lower(tok_[0]);
            if (key == "order") {
                orderLine = line_;
                s_.rootOrder.clear();
                for (std::size_t i = 1; i < tok_.size(); ++i) {
                    const std::optional<Channel> c = dofChannel(tok_[i]);
                    if (!c)
                        fail(QStringLiteral("expected TX TY TZ RX RY RZ in the root order, found %1").arg(quoted(tok_[i])));
                    for (Channel have : s_.rootOrder)
                        if (have == *c)
                            fail(QStringLiteral("%1 twice in the root order").arg(qs(tok_[i])));
                    s_.rootOrder.push_back(*c);
                }
            } else if (key == "axis") {
                s_.rootAxisOrder = order(1, QStringLiteral("the root axis order"));
                endOfLine(2);
            } else if (key == "position") {
                s_.rootPosition = vec3(QStringLiteral("position"), false);
            } else if (key == "orientation") {
                s_.rootOrientationDegrees = vec3(QStringLiteral("orientation"), true);
            } else {
                fail(QStringLiteral("expected order, axis, position or orientation in :root, found %1").arg(quoted(tok_[0])));
            }
        }
        checkOrder();
    }

    void parseBones()
    {
        while (nextLine()) {
            if (atSection()) {
                unread();
                return;
            }
            if (lower(tok_[0]) != "begin")
                fail(QStringLiteral("expected 'begin' of a bone in :bonedata, found %1").arg(quoted(tok_[0])));
            endOfLine(1);
            parseBone();
        }
    }

    void parseBone()
    {
        AsfBone b;
        b.line = line_;
        b.parent = -2;   // not yet in the hierarchy
        bool hasName = false, hasDirection = false, hasLength = false, hasLimits = false;
        int directionLine = 0, lengthLine = 0;
        for (;;) {
            if (!nextLine())
                fail(QStringLiteral("unexpected end of file: expected 'end' closing the bone begun on line %1").arg(b.line));
            if (atSection())
                fail(QStringLiteral("expected 'end' closing the bone begun on line %1, found %2").arg(b.line).arg(quoted(tok_[0])));
            const QByteArray key = lower(tok_[0]);
            if (key == "end") {
                endOfLine(1);
                break;
            } else if (key == "id") {
                const std::optional<long long> id = tok_.size() > 1 ? scan::parseInteger(tok_[1]) : std::nullopt;
                if (!id)
                    fail(QStringLiteral("expected a whole number after id, found %1").arg(quoted(tok_.size() > 1 ? tok_[1] : std::string_view())));
                b.id = int(*id);
                endOfLine(2);
            } else if (key == "name") {
                if (tok_.size() < 2)
                    fail(QStringLiteral("expected a bone name after 'name'"));
                b.name = qs(tok_[1]);
                hasName = true;
                endOfLine(2);
            } else if (key == "direction") {
                b.direction = vec3(QStringLiteral("direction"), false);
                hasDirection = true;
                directionLine = line_;
            } else if (key == "length") {
                b.length = bounded(1, QStringLiteral("the bone length"), false);
                if (b.length < 0.0)
                    fail(QStringLiteral("the bone length must be > 0, found %1").arg(quoted(tok_[1])));
                hasLength = true;
                lengthLine = line_;
                endOfLine(2);
            } else if (key == "axis") {
                for (int i = 0; i < 3; ++i)
                    b.axisDegrees[i] = bounded(std::size_t(i) + 1, QStringLiteral("3 angles and an order after axis"), true);
                if (tok_.size() > 4)
                    b.axisOrder = order(4, QStringLiteral("the axis order"));
                endOfLine(5);
            } else if (key == "dof") {
                if (!b.dof.empty())
                    fail(QStringLiteral("second dof line in bone %1").arg(scan::quotedName(b.name)));
                for (std::size_t i = 1; i < tok_.size(); ++i) {
                    const std::optional<Channel> c = dofChannel(tok_[i]);
                    if (!c)
                        fail(lower(tok_[i]) == "l"
                                 ? QStringLiteral("dof 'l' (bone stretch) is not supported")
                                 : QStringLiteral("expected rx ry rz tx ty tz after dof, found %1").arg(quoted(tok_[i])));
                    for (Channel have : b.dof)
                        if (have == *c)
                            fail(QStringLiteral("%1 twice in the dof of bone %2").arg(quoted(tok_[i]), scan::quotedName(b.name)));
                    b.dof.push_back(*c);
                }
            } else if (key == "limits") {
                if (b.dof.empty())
                    fail(QStringLiteral("limits before (or without) dof in the bone begun on line %1").arg(b.line));
                parseLimits(b);
                hasLimits = true;
            } else if (key == "bodymass" || key == "cofmass") {
                continue;
            } else {
                fail(QStringLiteral("expected id, name, direction, length, axis, dof, limits or end in a bone, found %1").arg(quoted(tok_[0])));
            }
        }
        const int endLine = line_;
        if (!hasName || !hasDirection || !hasLength)
            fail(QStringLiteral("the bone begun on line %1 lacks %2")
                     .arg(b.line)
                     .arg(!hasName ? QStringLiteral("a name") : !hasDirection ? QStringLiteral("a direction") : QStringLiteral("a length")),
                 endLine);
        if (b.name.compare(QLatin1String("root"), Qt::CaseInsensitive) == 0)
            fail(QStringLiteral("a bone cannot be called 'root'"), endLine);
        if (s_.boneIndex(b.name) >= 0)
            fail(QStringLiteral("second bone named %1").arg(scan::quotedName(b.name)), endLine);
        // A bone with no length or no direction has no tip: every limb through it
        // would fold onto one point (and a virtual capture divide by its length).
        if (b.length == 0.0)
            fail(QStringLiteral("bone %1 has length 0: a bone needs a length > 0").arg(scan::quotedName(b.name)), lengthLine);
        if (b.direction.norm() < io::kMinDirectionLength)
            fail(QStringLiteral("bone %1 has direction (%2, %3, %4): a bone needs a direction of length > 0")
                     .arg(scan::quotedName(b.name))
                     .arg(b.direction.x()).arg(b.direction.y()).arg(b.direction.z()),
                 directionLine);
        if (std::abs(b.direction.norm() - 1.0) > 1e-3)
            s_.notes << QStringLiteral("bone %1: direction length %2, not 1").arg(scan::quotedName(b.name)).arg(b.direction.norm());
        if (!hasLimits)
            b.limits.assign(b.dof.size(), {-INFINITY, INFINITY});
        s_.bones.push_back(std::move(b));
    }

    void parseLimits(AsfBone& b)
    {
        const std::size_t need = 2 * b.dof.size();
        std::vector<double> v;
        std::size_t i = 1;
        for (;;) {
            for (; i < tok_.size(); ++i) {
                if (v.size() == need)
                    fail(QStringLiteral("more limits than the %1 dof of bone %2: %3").arg(b.dof.size()).arg(scan::quotedName(b.name), quoted(tok_[i])));
                const std::optional<double> x = limitValue(tok_[i]);
                if (!x)
                    fail(QStringLiteral("expected a limit value (a number or inf), found %1").arg(quoted(tok_[i])));
                v.push_back(*x);
            }
            if (v.size() == need)
                break;
            if (!nextLine())
                fail(QStringLiteral("unexpected end of file: expected %1 limit pair(s) for bone %2").arg(b.dof.size()).arg(scan::quotedName(b.name)));
            if (!limitValue(tok_[0]))
                fail(QStringLiteral("expected %1 limit pair(s) for the %1 dof of bone %2, found %3 value(s) then %4")
                         .arg(b.dof.size())
                         .arg(scan::quotedName(b.name))
                         .arg(v.size())
                         .arg(quoted(tok_[0])));
            i = 0;
        }
        b.limits.clear();
        for (std::size_t k = 0; k < b.dof.size(); ++k) {
            if (v[2 * k] > v[2 * k + 1])
                fail(QStringLiteral("limit %1 of bone %2: minimum %3 above maximum %4").arg(k).arg(scan::quotedName(b.name)).arg(v[2 * k]).arg(v[2 * k + 1]));
            b.limits.push_back({v[2 * k], v[2 * k + 1]});
        }
    }

    void parseHierarchy()
    {
        if (!nextLine() || lower(tok_[0]) != "begin")
            fail(QStringLiteral("expected 'begin' after :hierarchy, found %1").arg(quoted(tok_.empty() ? std::string_view() : tok_[0])));
        endOfLine(1);
        for (;;) {
            if (!nextLine())
                fail(QStringLiteral("unexpected end of file: expected 'end' closing the :hierarchy"));
            if (atSection())
                fail(QStringLiteral("expected 'end' closing the :hierarchy, found %1").arg(quoted(tok_[0])));
            if (lower(tok_[0]) == "end") {
                endOfLine(1);
                return;
            }
            const QString parentName = qs(tok_[0]);
            const bool parentIsRoot = parentName.compare(QLatin1String("root"), Qt::CaseInsensitive) == 0;
            const int parent = parentIsRoot ? -1 : s_.boneIndex(parentName);
            if (!parentIsRoot && parent < 0)
                fail(QStringLiteral("unknown bone %1 in the :hierarchy").arg(quoted(tok_[0])));
            if (tok_.size() < 2)
                fail(QStringLiteral("expected the children of %1 after it").arg(scan::quotedName(parentName)));
            for (std::size_t i = 1; i < tok_.size(); ++i) {
                const QString childName = qs(tok_[i]);
                const int child = s_.boneIndex(childName);
                if (child < 0)
                    fail(QStringLiteral("unknown bone %1 in the :hierarchy%2")
                             .arg(quoted(tok_[i]),
                                  childName.compare(QLatin1String("root"), Qt::CaseInsensitive) == 0
                                      ? QStringLiteral(" (the root has no parent)") : QString()));
                AsfBone& c = s_.bones[std::size_t(child)];
                if (c.parent != -2)
                    fail(QStringLiteral("bone %1 is given a second parent (%2)").arg(scan::quotedName(childName), scan::quotedName(parentName)));
                // A cycle: the parent descends from the child.
                for (int a = parent; a >= 0; a = s_.bones[std::size_t(a)].parent)
                    if (a == child)
                        fail(QStringLiteral("the :hierarchy makes %1 its own ancestor").arg(scan::quotedName(childName)));
                c.parent = parent;
                (parentIsRoot ? s_.rootChildren : s_.bones[std::size_t(parent)].children).push_back(child);
            }
        }
    }

    void toDegrees()
    {
        constexpr double k = 180.0 / std::numbers::pi;
        s_.rootOrientationDegrees *= k;
        for (AsfBone& b : s_.bones) {
            b.axisDegrees *= k;
            for (std::size_t i = 0; i < b.dof.size(); ++i)
                if (isRotation(b.dof[i]))
                    b.limits[i] = {b.limits[i].first * k, b.limits[i].second * k};
        }
    }

    const std::vector<std::string_view>& lines_;
    AsfSkeleton& s_;
    std::vector<std::string_view> tok_;
    std::size_t next_ = 0;
    int line_ = 0;
};

} // namespace

Quat AsfBone::axisRotation() const
{
    return fixedAxesRotation(axisDegrees, axisOrder);
}

int AsfSkeleton::boneIndex(const QString& boneName) const
{
    for (std::size_t i = 0; i < bones.size(); ++i)
        if (bones[i].name == boneName)
            return int(i);
    return -1;
}

std::optional<AsfSkeleton> readAsfText(const QByteArray& text, const QString& fileName, QString* error)
{
    const std::vector<std::string_view> lines = scan::splitLines(text);
    AsfSkeleton s;
    s.sourceFile = fileName;
    try {
        AsfParser(lines, s).run();
    } catch (const ScanError& e) {
        if (error)
            *error = scan::located(fileName, e.line, e.message);
        return std::nullopt;
    }
    return s;
}

std::optional<AsfSkeleton> readAsfFile(const QString& path, QString* error)
{
    const std::optional<QByteArray> text = scan::readFile(path, io::FileKind::Skeleton, error);
    if (!text)
        return std::nullopt;
    return readAsfText(*text, path, error);
}

MotionClip clipFromAsf(const AsfSkeleton& s)
{
    MotionClip clip;
    clip.sourceFile = s.sourceFile;
    clip.format = QStringLiteral("asf/amc");
    clip.eulerConvention = EulerConvention::ExtrinsicAsListed;
    clip.metresPerUnit = s.metresPerUnit();
    clip.frameTime = 1.0 / 120.0;
    clip.notes = s.notes;
    clip.notes << QStringLiteral("units from :units length %1: %2 m per file unit (0.0254 / length)")
                      .arg(s.lengthUnit)
                      .arg(clip.metresPerUnit, 0, 'g', 6);

    Joint root;
    root.name = QStringLiteral("root");
    root.offset = s.rootPosition;
    root.channels = s.rootOrder;
    root.preRotation = fixedAxesRotation(s.rootOrientationDegrees, s.rootAxisOrder);
    clip.joints.push_back(root);
    clip.channelCount = int(root.channels.size());

    // Depth-first over the hierarchy, iteratively: (bone, its parent joint).
    std::vector<std::pair<int, int>> stack;
    for (auto it = s.rootChildren.rbegin(); it != s.rootChildren.rend(); ++it)
        stack.push_back({*it, 0});
    while (!stack.empty()) {
        const auto [bi, parentJoint] = stack.back();
        stack.pop_back();
        const AsfBone& b = s.bones[std::size_t(bi)];
        Joint j;
        j.name = b.name;
        j.parent = parentJoint;
        j.offset = b.parent < 0 ? Vec3::Zero() : s.bones[std::size_t(b.parent)].vector();
        j.channels = b.dof;
        j.firstChannel = clip.channelCount;
        j.axis = b.axisRotation();
        clip.channelCount += int(b.dof.size());
        clip.joints.push_back(j);
        const int self = int(clip.joints.size()) - 1;
        if (b.children.empty()) {
            Joint tip;
            tip.name = b.name + QStringLiteral("_end");
            tip.parent = self;
            tip.offset = b.vector();
            tip.endSite = true;
            clip.joints.push_back(tip);
        }
        for (auto it = b.children.rbegin(); it != b.children.rend(); ++it)
            stack.push_back({*it, self});
    }
    return clip;
}

} // namespace kg::mocap
