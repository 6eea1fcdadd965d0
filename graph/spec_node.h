// SpecNode: the base of a node declared with NodeSpec (node_spec.h).
//
// configure() (the compiling thread, graph/node.h) writes every bound parameter into its member, in
// declaration order, then calls configured() for the node's derived work (loading
// a file, converting units). A node cannot override configure() itself.
//
// Run-time state lives in one struct, `state_`: reset() assigns State{} and
// adoptState() copies the previous instance's whole struct, so neither can forget a
// field. State must copy and default-construct without allocating (fixed-size
// members only: numbers, Eigen fixed-size types, std::array), since both run on the
// scheduler thread, and must initialise every member (an Eigen vector's default
// constructor leaves it uninitialised: write Vec3::Zero()). A node with more to do on reset or adoption overrides them and
// calls SpecNode's version.
#pragma once

#include "node.h"
#include "param_binding.h"

#include <memory>

namespace kg {

template <typename N>
class NodeSpec;

struct NoState {};

template <typename N, typename State = NoState>
class SpecNode : public Node {
public:
    bool configure(const ParamValues& params, QString* error) final
    {
        if (bindings_ && !bindings_->apply(static_cast<N&>(*this), params, error))
            return false;
        return configured(error);
    }
    void reset() override { state_ = State{}; }
    void adoptState(Node& previous) override { state_ = static_cast<SpecNode&>(previous).state_; }

protected:
    // Control thread, after the bound members are set. May allocate. Returns false
    // with *error (naming the parameter) when the node cannot run with these values.
    virtual bool configured(QString* error)
    {
        (void)error;
        return true;
    }

    State state_{};

private:
    friend class NodeSpec<N>;
    // Set by the factory NodeSpec builds; null for an instance made by hand (then
    // configure() binds nothing).
    std::shared_ptr<const ParamBindings<N>> bindings_;
};

} // namespace kg
