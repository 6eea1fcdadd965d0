#include "compile_steps.h"

#include "io/bounded_file.h"



#include <algorithm>
#include <new>
#include <queue>

namespace kg::compile {

namespace {

std::size_t alignUp(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

int indexOf(const GraphSnapshot& s, NodeId id)
{
    const NodeSnapshot* n = s.node(id);
    return n ? int(n - s.nodes.data()) : -1;
}

// The value an unconnected input holds: a same-named parameter of the same shape, or
// the type's default.
void initConstantInput(const NodeTypeInfo& t, const PortSpec& port, const ParamValues& params, void* slot)
{
    const ParamSpec* p = t.param(port.name);
    if (!p)
        return;
    if (port.type == typeId<Scalar>() && (p->type == ParamType::Scalar || p->type == ParamType::Int))
        *static_cast<Scalar*>(slot) = params.scalar(p->name);
    else if (port.type == typeId<Vec3>() && p->type == ParamType::Vec3)
        *static_cast<Vec3*>(slot) = params.vec3(p->name);
}

} // namespace

void resolveTypes(const GraphSnapshot& s, Errors& errors)
{
    for (const NodeSnapshot& n : s.nodes)
        if (!n.typeInfo)
            errors.append({n.id, {}, QStringLiteral("%1: unknown node type '%2' (is its plugin loaded?)").arg(n.name, io::quoteInput(n.type)),
                           CompileErrorKind::UnknownType});
}

LinkTable checkLinks(const GraphSnapshot& s, Errors& errors)
{
    LinkTable t;
    t.drivers.resize(s.nodes.size());
    t.downstream.resize(s.nodes.size());
    for (std::size_t n = 0; n < s.nodes.size(); ++n)
        if (s.nodes[n].typeInfo)
            t.drivers[n].assign(s.nodes[n].typeInfo->inputs.size(), {-1, -1});
    // The rules of graph/link_rules.h, as the document checks them before a link is
    // made; the cycle rule is orderNodes'.
    auto refuse = [&](NodeId node, const QString& port, const LinkCheck& c) {
        errors.append({node, port, c.message, CompileErrorKind::Link, c.error});
    };
    for (const LinkSnapshot& l : s.links) {
        const int from = indexOf(s, l.fromNode);
        const int to = indexOf(s, l.toNode);
        if (from < 0 || to < 0) {
            refuse(to >= 0 ? l.toNode : l.fromNode, l.toPort,
                   missingNode(s.describePort(l.fromNode, l.fromPort), s.describePort(l.toNode, l.toPort), from < 0 ? l.fromNode : l.toNode));
            continue;
        }
        const NodeSnapshot& fn = s.nodes[size_t(from)];
        const NodeSnapshot& tn = s.nodes[size_t(to)];
        if (!fn.typeInfo || !tn.typeInfo)
            continue;   // reported by resolveTypes
        const LinkEnd a{fn.id, fn.name, fn.type, fn.typeInfo, l.fromPort};
        const LinkEnd b{tn.id, tn.name, tn.type, tn.typeInfo, l.toPort};
        int o = -1, i = -1;
        if (const LinkCheck c = checkLinkEnds(a, b, &o, &i); !c.ok()) {
            // A missing output is the source's error; every other the target input's.
            const bool atSource = c.error == LinkError::UnknownPort && fn.typeInfo->outputIndex(l.fromPort) < 0;
            refuse(atSource ? l.fromNode : l.toNode, atSource ? l.fromPort : l.toPort, c);
            continue;
        }
        std::pair<int, int>& driver = t.drivers[size_t(to)][size_t(i)];
        if (driver.first >= 0) {
            const NodeSnapshot& first = s.nodes[size_t(driver.first)];
            refuse(l.toNode, l.toPort,
                   alreadyDriven(b, s.describePort(first.id, first.typeInfo->outputs[size_t(driver.second)].name), a.describe()));
            continue;
        }
        driver = {from, o};
        t.downstream[size_t(from)].push_back(to);
    }
    for (std::vector<int>& d : t.downstream) {
        std::sort(d.begin(), d.end());
        d.erase(std::unique(d.begin(), d.end()), d.end());
    }
    return t;
}

std::vector<int> orderNodes(const GraphSnapshot& s, const LinkTable& links, Errors& errors)
{
    std::vector<int> indegree(s.nodes.size(), 0);
    for (const std::vector<int>& tos : links.downstream)
        for (int to : tos)
            ++indegree[size_t(to)];
    std::priority_queue<int, std::vector<int>, std::greater<>> ready;   // ascending index = ascending id
    for (std::size_t n = 0; n < s.nodes.size(); ++n)
        if (indegree[n] == 0)
            ready.push(int(n));
    std::vector<int> order;
    order.reserve(s.nodes.size());
    while (!ready.empty()) {
        const int n = ready.top();
        ready.pop();
        order.push_back(n);
        for (int to : links.downstream[size_t(n)])
            if (--indegree[size_t(to)] == 0)
                ready.push(to);
    }
    if (order.size() == s.nodes.size())
        return order;
    QStringList inCycle;
    int first = -1;
    for (std::size_t n = 0; n < s.nodes.size(); ++n)
        if (indegree[n] > 0) {
            inCycle << s.nodes[n].name;
            if (first < 0)
                first = int(n);
        }
    errors.append({s.nodes[size_t(first)].id, {}, cycleThrough(inCycle), CompileErrorKind::Link, LinkError::Cycle});
    return {};
}

ParamValues resolveParams(const GraphSnapshot& s, const NodeSnapshot& n)
{
    QVariantMap values;
    for (const ParamSpec& p : n.typeInfo->params) {
        QVariant v = n.params.contains(p.name) ? n.params.value(p.name)
                                               : checkParamValue(p, p.defaultValue, nullptr).value_or(QVariant());
        if (p.isFilePath)
            v = resolveFilePath(v.toString(), s.baseDirectory);
        values[p.name] = v;
    }
    return ParamValues(values);
}

std::vector<Instance> configureNodes(const GraphSnapshot& s, const std::vector<int>& order,
                                     const PrepareContext& prepare, const InstanceCache& previous, Errors& errors)
{
    std::vector<Instance> out;
    out.reserve(order.size());
    for (int index : order) {
        const NodeSnapshot& n = s.nodes[size_t(index)];
        Instance inst;
        if (n.bypassed) {
            inst.bypassed = true;
            out.push_back(std::move(inst));
            continue;
        }
        auto it = std::lower_bound(previous.begin(), previous.end(), n.id,
                                   [](const InstanceRecord& r, NodeId id) { return r.id < id; });
        if (it != previous.end() && it->id == n.id && it->type == n.typeInfo && it->rate == prepare.rate
            && it->params == n.params && it->baseDirectory == s.baseDirectory) {
            inst.node = it->node.lock();
            inst.reused = bool(inst.node);
            if (inst.reused)
                inst.params = it->resolved;
        }
        if (!inst.node) {
            inst.params = resolveParams(s, n);
            std::unique_ptr<Node> made = n.typeInfo->create();
            QString why;
            if (!made || !made->configure(inst.params, &why)) {
                errors.append({n.id, {}, QStringLiteral("%1: %2").arg(n.name, why.isEmpty() ? QStringLiteral("cannot be configured") : why)});
                out.push_back({});
                continue;
            }
            made->prepare(prepare);
            inst.node = std::move(made);
        }
        out.push_back(std::move(inst));
    }
    return out;
}

void checkUsedOutputs(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                      const std::vector<Instance>& instances, Errors& errors)
{
    std::vector<std::vector<bool>> used(s.nodes.size());
    for (const auto& inputs : links.drivers)
        for (const auto& [from, output] : inputs)
            if (from >= 0) {
                std::vector<bool>& u = used[size_t(from)];
                u.resize(s.nodes[size_t(from)].typeInfo->outputs.size(), false);
                u[size_t(output)] = true;
            }
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Node* node = instances[i].node.get();
        const std::vector<bool>& u = used[size_t(order[i])];
        if (!node)
            continue;
        const NodeSnapshot& n = s.nodes[size_t(order[i])];
        for (std::size_t o = 0; o < u.size(); ++o) {
            if (!u[o])
                continue;
            const QString why = node->unservedOutput(int(o));
            if (!why.isEmpty()) {
                const QString& port = n.typeInfo->outputs[o].name;
                errors.append({n.id, port, QStringLiteral("%1.%2: %3").arg(n.name, port, why), CompileErrorKind::UnservedOutput});
            }
        }
    }
}

InstanceCache recordInstances(const GraphSnapshot& s, const std::vector<int>& order,
                              const std::vector<Instance>& instances)
{
    InstanceCache cache;
    cache.reserve(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        const NodeSnapshot& n = s.nodes[size_t(order[i])];
        cache.push_back({n.id, n.typeInfo, n.params, s.rate, s.baseDirectory, instances[i].params, instances[i].node});
    }
    std::sort(cache.begin(), cache.end(), [](const InstanceRecord& a, const InstanceRecord& b) { return a.id < b.id; });
    return cache;
}

PlanBuilder::PlanBuilder(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                         std::vector<Instance> instances)
    : s_(s), links_(links), order_(order), instances_(std::move(instances)), opOfNode_(s.nodes.size(), -1),
      plan_(new Plan())
{
    plan_->rate_ = s.rate;
    plan_->info_.reserve(order_.size());
    plan_->nodes_.reserve(order_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) {
        if (instances_[i].bypassed)
            continue;
        const NodeSnapshot& n = s.nodes[size_t(order_[i])];
        opOfNode_[size_t(order_[i])] = int(ops_.size());
        ops_.push_back(int(i));
        Plan::OpInfo info;
        info.id = n.id;
        info.name = n.name;
        info.type = n.type;
        info.typeInfo = n.typeInfo;
        info.mismatches = instances_[i].mismatches;
        plan_->info_.push_back(std::move(info));
        plan_->nodes_.push_back(instances_[i].node);
        if (instances_[i].reused)
            ++plan_->reusedNodes_;
    }
}

void PlanBuilder::allocateSlots()
{
    Plan& p = *plan_;
    // Sized up front: the ops' spans point into these tables.
    std::size_t ports = 0, inputs = 0, bypassed = 0;
    for (const Plan::OpInfo& op : p.info_) {
        ports += op.typeInfo->inputs.size() + op.typeInfo->outputs.size();
        inputs += op.typeInfo->inputs.size();
    }
    for (std::size_t i = 0; i < order_.size(); ++i)
        if (instances_[i].bypassed)
            bypassed += s_.nodes[size_t(order_[i])].typeInfo->outputs.size();
    p.slotTable_.assign(ports, -1);
    p.linkedTable_.assign(inputs, 0);
    bypassSlots_.assign(bypassed, -1);
    p.slots_.reserve(ports + bypassed);
    outputsOfNode_.assign(s_.nodes.size(), nullptr);
    int* slotAt = p.slotTable_.data();
    char* linkedAt = p.linkedTable_.data();
    int* bypassAt = bypassSlots_.data();
    auto newSlot = [&](TypeId type) {
        p.slots_.push_back({type, 0, nullptr});
        return int(p.slots_.size() - 1);
    };
    // Outputs of the ops first, in op order, then inputs in evaluation order (the
    // numbering --dump-plan and the golden plans show).
    for (std::size_t op = 0; op < p.info_.size(); ++op) {
        Plan::OpInfo& info = p.info_[op];
        outputsOfNode_[size_t(order_[size_t(ops_[op])])] = slotAt;
        info.outputSlots = std::span<const int>(slotAt, info.typeInfo->outputs.size());
        for (const PortSpec& port : info.typeInfo->outputs)
            *slotAt++ = newSlot(port.type);
    }
    for (std::size_t i = 0; i < order_.size(); ++i) {
        const int node = order_[i];
        const NodeTypeInfo& t = *s_.nodes[size_t(node)].typeInfo;
        const auto& drivers = links_.drivers[size_t(node)];
        auto driverSlot = [&](std::size_t in) {
            const auto [fromNode, fromOutput] = drivers[in];
            return fromNode >= 0 ? outputsOfNode_[size_t(fromNode)][fromOutput] : -1;
        };
        if (instances_[i].bypassed) {
            outputsOfNode_[size_t(node)] = bypassAt;
            for (const PortSpec& out : t.outputs) {
                int slot = -1;
                for (std::size_t in = 0; in < t.inputs.size() && slot < 0; ++in)
                    if (t.inputs[in].type == out.type)
                        slot = driverSlot(in);
                *bypassAt++ = slot >= 0 ? slot : newSlot(out.type);
            }
            continue;
        }
        Plan::OpInfo& info = p.info_[size_t(opOfNode_[size_t(node)])];
        int* first = slotAt;
        char* firstLinked = linkedAt;
        for (std::size_t in = 0; in < t.inputs.size(); ++in) {
            const int slot = driverSlot(in);
            *slotAt++ = slot >= 0 ? slot : newSlot(t.inputs[in].type);
            *linkedAt++ = slot >= 0 ? 1 : 0;
        }
        info.inputSlots = std::span<const int>(first, t.inputs.size());
        info.inputLinked = std::span<const char>(firstLinked, t.inputs.size());
    }
    std::size_t offset = 0;
    std::vector<const TypeInfo*> infoOf;   // by TypeId: one type-table look-up per type, not per slot
    for (Plan::SlotInfo& slot : p.slots_) {
        if (slot.type >= infoOf.size())
            infoOf.resize(std::size_t(slot.type) + 1, nullptr);
        if (!infoOf[slot.type])
            infoOf[slot.type] = TypeTable::instance().find(slot.type);
        const TypeInfo* t = infoOf[slot.type];
        slot.info = t;
        offset = alignUp(offset, std::max<std::size_t>(t->align, 8));
        slot.offset = offset;
        offset += t->size;
    }
    p.arenaSize_ = std::max<std::size_t>(alignUp(offset, 64), 64);
    p.arena_ = static_cast<std::byte*>(::operator new(p.arenaSize_, std::align_val_t(64)));
    for (const Plan::SlotInfo& slot : p.slots_)
        slot.info->construct(p.arena_ + slot.offset);
}

void PlanBuilder::bindPorts()
{
    Plan& p = *plan_;
    std::size_t inTotal = 0, outTotal = 0;
    for (std::size_t i = 0; i < p.info_.size(); ++i) {
        const Plan::OpInfo& op = p.info_[i];
        for (std::size_t in = 0; in < op.inputSlots.size(); ++in)
            if (!op.inputLinked[in])
                initConstantInput(*op.typeInfo, op.typeInfo->inputs[in], instances_[size_t(ops_[i])].params,
                                  p.arena_ + p.slots_[size_t(op.inputSlots[in])].offset);
        inTotal += op.inputSlots.size();
        outTotal += op.outputSlots.size();
    }
    // Reserved up front: the port tables point into these vectors.
    p.inPtrs_.reserve(inTotal);
    p.outPtrs_.reserve(outTotal);
    p.ops_.reserve(p.info_.size());
    p.byId_.reserve(p.info_.size());
    for (std::size_t i = 0; i < p.info_.size(); ++i) {
        const Plan::OpInfo& op = p.info_[i];
        PortIO io;
        io.in = p.inPtrs_.data() + p.inPtrs_.size();
        io.out = p.outPtrs_.data() + p.outPtrs_.size();
        for (int slot : op.inputSlots)
            p.inPtrs_.push_back(p.arena_ + p.slots_[size_t(slot)].offset);
        for (std::size_t in = 0; in < op.inputSlots.size() && in < 64; ++in)
            if (op.inputLinked[in])
                io.linked |= std::uint64_t(1) << in;
        for (int slot : op.outputSlots)
            p.outPtrs_.push_back(p.arena_ + p.slots_[size_t(slot)].offset);
        p.ops_.push_back({p.nodes_[i].get(), io});
        p.byId_.emplace_back(op.id, int(i));
    }
    std::sort(p.byId_.begin(), p.byId_.end());
    p.stats_.reset(new OpStats[std::max<std::size_t>(p.info_.size(), 1)]);
}

void PlanBuilder::attachTaps()
{
    Plan& p = *plan_;
    for (const TapSnapshot& tap : s_.taps) {
        const int n = indexOf(s_, tap.node);
        if (n < 0 || !tap.ring)
            continue;
        const NodeTypeInfo* t = s_.nodes[size_t(n)].typeInfo;
        const int o = t ? t->outputIndex(tap.port) : -1;
        if (o < 0)
            continue;
        const int slot = outputsOfNode_[size_t(n)][o];
        if (p.slots_[size_t(slot)].type != tap.ring->type())
            continue;
        p.taps_.push_back({p.arena_ + p.slots_[size_t(slot)].offset, tap.ring.get()});
        p.rings_.push_back(tap.ring);
        p.tapNames_.emplace_back(tap.node, tap.port);
    }
}

} // namespace kg::compile
