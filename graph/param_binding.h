// Parameters bound to members of a node class: what NodeSpec declares and what
// SpecNode::configure applies.
//
// Thread: apply() runs on the compiling thread (configure time, graph/node.h) and may allocate; a
// ParamBindings is immutable once its NodeSpec is built and is shared, read-only,
// by every instance of the type.
#pragma once

#include "params.h"

#include <functional>
#include <vector>

namespace kg {

// One enumerator and its name in files and the UI. A node lists its enum's values
// once, as an array of these; the declaration (ParamSpec::enumValues, in array order)
// and the binding both come from that array.
template <typename E>
struct EnumName {
    E value;
    const char* name;
};

template <typename N>
class ParamBindings {
public:
    // Writes one parameter into a member of `node`; false with *error (naming the
    // parameter) when the value cannot be used.
    using Apply = std::function<bool(N& node, const ParamValues& values, QString* error)>;

    void add(Apply apply) { applies_.push_back(std::move(apply)); }

    // In declaration order; stops at the first failure.
    bool apply(N& node, const ParamValues& values, QString* error) const
    {
        for (const Apply& a : applies_)
            if (!a(node, values, error))
                return false;
        return true;
    }

private:
    std::vector<Apply> applies_;
};

} // namespace kg
