// Step 4c of the compile (compile_steps.h): each node that implements
// GraphContextCheck is told what surrounds it and answers with its mismatches.
#include "compile_steps.h"
#include "graph_context.h"

namespace kg::compile {

namespace {

// What node index `from`'s output `output` carries as State labels, if it says.
void labelsOf(const Instance* driver, int output, InputContext* in)
{
    if (!driver || !driver->node || driver->bypassed)
        return;   // a bypassed node passes its input through: its labels are not its own
    if (const auto* source = dynamic_cast<const StateLabelSource*>(driver->node.get())) {
        in->labels = source->stateLabels(output);
        in->labelsKnown = !in->labels.isEmpty();
    }
}

} // namespace

void checkGraphContext(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                       std::vector<Instance>& instances)
{
    std::vector<int> instanceOf(s.nodes.size(), -1);   // node index -> index into instances
    for (std::size_t i = 0; i < order.size(); ++i)
        instanceOf[size_t(order[i])] = int(i);
    // Who each output feeds, "node.port", built once.
    std::vector<std::vector<QStringList>> feeds(s.nodes.size());
    for (std::size_t to = 0; to < links.drivers.size(); ++to)
        for (std::size_t input = 0; input < links.drivers[to].size(); ++input) {
            const auto [from, output] = links.drivers[to][input];
            if (from < 0)
                continue;
            auto& f = feeds[size_t(from)];
            f.resize(s.nodes[size_t(from)].typeInfo->outputs.size());
            const NodeSnapshot& target = s.nodes[to];
            f[size_t(output)] << s.describePort(target.id, target.typeInfo->inputs[input].name);
        }
    for (std::size_t i = 0; i < order.size(); ++i) {
        Instance& inst = instances[i];
        inst.mismatches.clear();
        const auto* check = inst.node && !inst.bypassed ? dynamic_cast<const GraphContextCheck*>(inst.node.get()) : nullptr;
        if (!check)
            continue;
        const int n = order[i];
        const NodeSnapshot& node = s.nodes[size_t(n)];
        NodeGraphContext context;
        context.sport = s.sport;
        context.inputs.resize(node.typeInfo->inputs.size());
        for (std::size_t input = 0; input < context.inputs.size(); ++input) {
            const auto [from, output] = links.drivers[size_t(n)][input];
            if (from < 0)
                continue;
            InputContext& in = context.inputs[input];
            in.linked = true;
            in.from = s.describePort(s.nodes[size_t(from)].id, s.nodes[size_t(from)].typeInfo->outputs[size_t(output)].name);
            const int d = instanceOf[size_t(from)];
            labelsOf(d >= 0 ? &instances[size_t(d)] : nullptr, output, &in);
        }
        context.outputFeeds = feeds[size_t(n)];
        context.outputFeeds.resize(node.typeInfo->outputs.size());
        inst.mismatches = check->graphMismatches(context);
    }
}

} // namespace kg::compile
