#include "subnetwork_ports.h"

namespace kg {

SubnetworkPorts subnetworkPorts(const GraphDocument& doc, const QSet<NodeId>& members)
{
    SubnetworkPorts out;
    for (const Link& l : doc.links()) {
        const bool fromIn = members.contains(l.fromNode);
        const bool toIn = members.contains(l.toNode);
        const ProbeRef source{l.fromNode, l.fromPort};
        if (!fromIn && toIn && !out.inputs.contains(source))
            out.inputs.append(source);
        else if (fromIn && !toIn && !out.outputs.contains(source))
            out.outputs.append(source);
    }
    return out;
}

} // namespace kg
