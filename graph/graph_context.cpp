// The interfaces' key functions: their type_info lives in the engine library, so a
// plugin's node and the compiler's dynamic_cast agree on one type.
#include "graph_context.h"

namespace kg {

StateLabelSource::~StateLabelSource() = default;
GraphContextCheck::~GraphContextCheck() = default;

} // namespace kg
