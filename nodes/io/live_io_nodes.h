// The live network I/O nodes (VMC protocol, VRChat OSC trackers): type declarations.
#pragma once

#include "graph/node.h"

namespace kg::nodes {

NodeTypeInfo vmcOutNodeType();          // io.vmc_out
NodeTypeInfo vrchatTrackersNodeType();  // io.vrchat_trackers
NodeTypeInfo vmcInNodeType();           // source.vmc_in

} // namespace kg::nodes

namespace kg::nodes {

// What a runner needs from a node that streams to another program: whether it is
// on. A batch run (kinegraph-cli run) of a graph with a streaming output paces its
// frames at the graph's rate in real time instead of running as fast as it can, so
// the receiver sees the motion at its speed (runs/offline_run.h runPlanPaced).
// Thread: control thread (before the run starts).
class LiveOutput {
public:
    virtual ~LiveOutput() = default;
    virtual bool isStreaming() const = 0;
    // "io.vmc_out udp 127.0.0.1:39539: 600 frames, 1200 datagrams (largest 1396 bytes), 0 refused, 0 dropped"
    virtual QString streamStatus() const = 0;
};

} // namespace kg::nodes
