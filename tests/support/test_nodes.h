// Node types and helpers that exist only for the tests. Control thread unless noted.
#pragma once

#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/node_registry.h"

#include <atomic>
#include <memory>

namespace kg::test {

// Registers the built-in nodes plus:
//  test.counter   out count (Scalar: frames processed by this node's state, carried
//                 across plan swaps), out frame (Scalar: FrameContext::frame),
//                 out time (Scalar); param step (added per frame).
//  test.sink      in x (Scalar); remembers the last value (for checks).
//  test.burn      in x, out y: y = x, after `iterations` dependent multiply-adds.
void registerTestNodes(NodeRegistry& registry);

// Registers (besides whatever is there) a type at version 2, with an upgrade hook:
//  test.gain      in x, out y = x * gain + bias; params gain, bias (Scalar).
//                 Version 1 had "percent" (gain * 100) instead of "gain"; the upgrade
//                 renames and rescales it, and fails when percent is not a number.
void registerVersionedTestNodes(NodeRegistry& registry);

// Builds a document: `nodes` is "name=type name=type ...", each link "a.out->b.in".
// Returns false (with a QWARN naming the bad item) on an unknown type or a refused link.
bool buildGraph(GraphDocument& doc, const QString& nodes, const QStringList& links);

// Compiles or fails the current test.
std::unique_ptr<Plan> compileOrFail(const GraphDocument& doc, const ProbeSet* probes = nullptr, double rate = 60.0);

} // namespace kg::test
