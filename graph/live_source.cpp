#include "live_source.h"

#include "plan.h"

namespace kg {

LiveSource* findLiveSource(const Plan& plan)
{
    for (std::size_t i = 0; i < plan.opCount(); ++i)
        if (auto* live = dynamic_cast<LiveSource*>(&plan.node(i)); live && live->isLive())
            return live;
    return nullptr;
}

} // namespace kg
