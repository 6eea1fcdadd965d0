// time.oscillator: a periodic signal. The phase is integrated frame by frame, so a
// frequency change (a wire or an edit) never makes the output jump, and the phase is
// carried across plan swaps.
#include "basic_nodes.h"

#include "graph/node_spec.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

enum class Wave { Sine, Square, Triangle, Saw };
constexpr EnumName<Wave> kWaves[] = {
    {Wave::Sine, "sine"}, {Wave::Square, "square"}, {Wave::Triangle, "triangle"}, {Wave::Saw, "saw"}};

struct OscillatorState {
    double phase = 0.0;   // cycles, [0, 1)
};

class OscillatorNode final : public SpecNode<OscillatorNode, OscillatorState> {
public:
    static NodeSpec<OscillatorNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        double& phase = state_.phase;
        const double freq = io.input<Scalar>(0);
        if (!std::isfinite(freq)) {
            reportProblem("frequency is not a finite number; holding the phase");
        } else {
            clearProblem();
            if (f.frame > 0)
                phase = std::fmod(phase + freq * f.dt, 1.0);
        }
        double x = std::fmod(phase + phase0_, 1.0);
        if (x < 0)
            x += 1.0;
        double y = 0.0;
        switch (wave_) {
        case Wave::Sine: y = std::sin(2.0 * std::numbers::pi * x); break;
        case Wave::Square: y = x < 0.5 ? 1.0 : -1.0; break;
        case Wave::Triangle: y = x < 0.5 ? 4.0 * x - 1.0 : 3.0 - 4.0 * x; break;
        case Wave::Saw: y = 2.0 * x - 1.0; break;
        }
        io.output<Scalar>(0) = offset_ + amplitude_ * y;
    }

private:
    bool configured(QString*) override
    {
        phase0_ = phaseDeg_ / 360.0;
        return true;
    }

    Wave wave_ = Wave::Sine;
    double amplitude_ = 1.0;
    double offset_ = 0.0;
    double phaseDeg_ = 0.0;
    double phase0_ = 0.0;   // cycles
};

NodeSpec<OscillatorNode> OscillatorNode::spec()
{
    using N = OscillatorNode;
    return NodeSpec<N>("time.oscillator", "Oscillator", "Time",
                       "offset + amplitude * wave(phase); the phase advances by frequency * dt each frame.")
        .in<Scalar>(0, "frequency", "Hz; the parameter of the same name when unconnected.")
        .out<Scalar>(0, "value")
        .choice("waveform", &N::wave_, kWaves, Wave::Sine, "Wave shape.")
        .scalar("frequency", nullptr, 1.0, {-1e6, 1e6}, "Hz", "Cycles per second.")
        .scalar("amplitude", &N::amplitude_, 1.0, {}, {}, "Peak deviation from offset.")
        .scalar("offset", &N::offset_, 0.0, {}, {}, "Centre value.")
        .scalar("phase", &N::phaseDeg_, 0.0, {-360.0, 360.0}, "deg", "Phase at frame 0.");
}

} // namespace

std::vector<NodeTypeInfo> oscillatorNodeTypes() { return {OscillatorNode::spec().info()}; }

} // namespace kg::nodes
