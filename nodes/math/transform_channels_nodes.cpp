// The paper's tracker variables: a transform as Tx, Ty, Tz (metres) and Rx, Ry, Rz
// (Euler YXZ, see body/euler.h), and back. Angles are in degrees by default,
// the unit the paper's regressions take; angle_unit = rad gives radians.
#include "nodes/basic/basic_nodes.h"

#include "body/euler.h"
#include "graph/node_spec.h"

#include <numbers>

namespace kg::nodes {
namespace {

enum class AngleUnit { Deg, Rad };
constexpr EnumName<AngleUnit> kAngleUnits[] = {{AngleUnit::Deg, "deg"}, {AngleUnit::Rad, "rad"}};

double angleScale(AngleUnit unit) { return unit == AngleUnit::Rad ? 1.0 : 180.0 / std::numbers::pi; }

// The six channels, in port order (Channel::tx .. Channel::rz).
struct Channel { enum { tx, ty, tz, rx, ry, rz, count }; };
const char* kChannels[] = {"tx", "ty", "tz", "rx", "ry", "rz"};

template <typename N>
NodeSpec<N>& unitParam(NodeSpec<N>& spec, AngleUnit N::*member)
{
    return spec.choice("angle_unit", member, kAngleUnits, AngleUnit::Deg, "Unit of rx, ry, rz.");
}

class Decompose final : public SpecNode<Decompose> {
public:
    static NodeSpec<Decompose> spec()
    {
        NodeSpec<Decompose> s("transform.decompose", "Decompose Transform", "Transform",
                              "Transform -> Tx, Ty, Tz (m) and Rx, Ry, Rz (Euler YXZ: R = Ry * Rx * Rz; Ry is yaw about +y).");
        s.in<Transform>(0, "in");
        for (int c = 0; c < Channel::count; ++c)
            s.out<Scalar>(c, kChannels[c]);
        return unitParam(s, &Decompose::unit_);
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& t = io.input<Transform>(0);
        const body::EulerYXZ e = body::eulerYXZFromQuat(t.rotation);
        io.output<Scalar>(Channel::tx) = t.position.x();
        io.output<Scalar>(Channel::ty) = t.position.y();
        io.output<Scalar>(Channel::tz) = t.position.z();
        io.output<Scalar>(Channel::rx) = e.rx * scale_;
        io.output<Scalar>(Channel::ry) = e.ry * scale_;
        io.output<Scalar>(Channel::rz) = e.rz * scale_;
    }

private:
    bool configured(QString*) override
    {
        scale_ = angleScale(unit_);
        return true;
    }

    AngleUnit unit_ = AngleUnit::Deg;
    double scale_ = 1.0;
};

class Compose final : public SpecNode<Compose> {
public:
    static NodeSpec<Compose> spec()
    {
        NodeSpec<Compose> s("transform.compose", "Compose Transform", "Transform",
                            "Tx, Ty, Tz (m) and Rx, Ry, Rz (Euler YXZ: R = Ry * Rx * Rz) -> Transform.");
        for (int c = 0; c < Channel::count; ++c) {
            s.in<Scalar>(c, kChannels[c]);
            s.scalar(kChannels[c], nullptr, 0.0, {}, {}, QStringLiteral("%1 while unconnected.").arg(kChannels[c]));
        }
        unitParam(s, &Compose::unit_);
        return s.out<Transform>(0, "out");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        Transform& t = io.output<Transform>(0);
        t.position = Vec3(io.input<Scalar>(Channel::tx), io.input<Scalar>(Channel::ty), io.input<Scalar>(Channel::tz));
        t.rotation = body::quatFromEulerYXZ({io.input<Scalar>(Channel::rx) * inv_, io.input<Scalar>(Channel::ry) * inv_,
                                       io.input<Scalar>(Channel::rz) * inv_});
    }

private:
    bool configured(QString*) override
    {
        inv_ = 1.0 / angleScale(unit_);
        return true;
    }

    AngleUnit unit_ = AngleUnit::Deg;
    double inv_ = 1.0;
};

} // namespace

std::vector<NodeTypeInfo> transformChannelNodeTypes() { return {Decompose::spec().info(), Compose::spec().info()}; }

} // namespace kg::nodes
