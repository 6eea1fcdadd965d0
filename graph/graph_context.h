// Compile-time checks of a node against the graph it is placed in (issue 24: "a
// mismatch between a file and the graph it is used in is a problem on the node").
//
// A node's files can be valid on their own and still mean nothing where they are
// used: a regression set for sword in a golf graph, a set without the states its
// classifier produces, a swivel model without a limb that an IK node reads. Such a
// node would run and hold a default silently. The compiler therefore tells each node
// that asks (by implementing GraphContextCheck) what surrounds it, after every node
// is configured, and records what it answers on the plan:
//   - the editor shows it as the node's problem while the graph runs;
//   - `kinegraph-cli eval` and `fit` refuse the graph (runs::compileForRun);
//   - `kinegraph-cli run` prints it on stderr and exits 1 unless --keep-going.
// It is not a compile error: the graph still runs in the editor, as a user building
// it expects while the set is being fitted.
//
// Both interfaces are optional and discovered with dynamic_cast, so a plugin built
// before them keeps working (its State outputs count as "labels unknown", which is
// never a mismatch).
// Thread: the compiling thread, after configure (a reused instance too: a wire
// edit re-runs the checks without configuring anything). Read only what configure
// set; may allocate; must not block.
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace kg {

// What reaches one input port at compile time.
struct InputContext {
    bool linked = false;
    QString from;           // the driving output, "node.port" (empty when unlinked)
    bool labelsKnown = false;
    QStringList labels;     // a State input driven by a StateLabelSource: every label it can carry
};

struct NodeGraphContext {
    // The sport the graph declares it is for ("sword", "bat", "golf"; the graph
    // file's "sport"); empty when it declares none.
    QString sport;
    std::vector<InputContext> inputs;            // one per input port, in declaration order
    std::vector<QStringList> outputFeeds;        // per output port: the inputs it drives, "node.port"
};

// A node with State outputs whose labels are known after configure.
class StateLabelSource {
public:
    virtual ~StateLabelSource();
    // Every label output `output` can carry; empty when it is not a State output or
    // its labels are not known in advance.
    virtual QStringList stateLabels(int output) const = 0;
};

// A node that checks itself against the graph around it.
class GraphContextCheck {
public:
    virtual ~GraphContextCheck();
    // One line per mismatch, without the node's name (the compiler prefixes it),
    // naming the file and what is missing; empty when it fits the graph.
    virtual QStringList graphMismatches(const NodeGraphContext& context) const = 0;
};

} // namespace kg
