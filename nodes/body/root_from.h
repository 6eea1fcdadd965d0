// Where a limb node takes its limb root from: the body's offsets on the segment, or
// a root input (e.g. mocap truth). One list for body.two_bone_ik, body.swivel_measure
// and body.pole_swivel.
#pragma once

#include "graph/param_binding.h"

namespace kg::nodes {

enum class RootFrom { Segment, Input };
inline constexpr EnumName<RootFrom> kRootFrom[] = {{RootFrom::Segment, "segment"}, {RootFrom::Input, "input"}};

} // namespace kg::nodes
