#include "graph_document.h"

#include "graph_rate.h"

#include "io/bounded_file.h"

#include "document_commands.h"
#include "node_registry.h"

#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <limits>
#include <vector>

namespace kg {

GraphDocument::GraphDocument(const NodeRegistry& registry, QObject* parent)
    : QObject(parent), registry_(registry)
{
    qRegisterMetaType<kg::Link>();
}

GraphDocument::~GraphDocument()
{
    // Commands refer to the document: drop them before the nodes go.
    undo_.clear();
}

NodeId GraphDocument::addNode(const QString& type, const QString& name, QString* error)
{
    if (!registry_.find(type)) {
        if (error)
            *error = QStringLiteral("unknown node type '%1'").arg(io::quoteInput(type));
        return kInvalidNode;
    }
    NodeRecord r;
    r.id = nextId_;
    r.type = type;
    r.typeVersion = registry_.find(type)->version;
    if (name.isEmpty()) {
        r.name = uniqueName(type.section('.', -1));
    } else if (!isValidNodeName(name)) {
        if (error)
            *error = nodeNameProblem(name);
        return kInvalidNode;
    } else if (findNode(name) != kInvalidNode) {
        if (error)
            *error = QStringLiteral("a node named '%1' already exists").arg(io::quoteInput(name));
        return kInvalidNode;
    } else {
        r.name = name;
    }
    pushCommand(new AddNodeCommand(*this, r));
    return r.id;
}

bool GraphDocument::removeNode(NodeId id)
{
    if (!node(id))
        return false;
    pushCommand(new RemoveNodeCommand(*this, id));
    return true;
}

LinkCheck GraphDocument::connectPorts(const Link& link)
{
    LinkCheck check = canConnect(link);
    if (check.ok())
        pushCommand(new ConnectCommand(*this, link));
    return check;
}

bool GraphDocument::disconnectPorts(const Link& link)
{
    if (!links_.contains(link))
        return false;
    pushCommand(new DisconnectCommand(*this, link));
    return true;
}

bool GraphDocument::setParam(NodeId id, const QString& param, const QVariant& value, QString* error)
{
    const NodeRecord* r = node(id);
    const NodeTypeInfo* t = typeOf(id);
    if (!r || !t) {
        if (error)
            *error = r ? QStringLiteral("%1 has unknown type '%2' (is its plugin loaded?); its parameters cannot be checked")
                             .arg(r->name, r->type)
                       : QStringLiteral("node %1 does not exist").arg(id);
        return false;
    }
    const ParamSpec* spec = t->param(param);
    if (!spec) {
        if (error)
            *error = QStringLiteral("%1 (%2) has no parameter '%3'").arg(r->name, r->type, io::quoteInput(param));
        return false;
    }
    QString why;
    const auto canonical = checkParamValue(*spec, value, &why);
    if (!canonical) {
        if (error)
            *error = QStringLiteral("%1.%2: %3").arg(r->name, param, why);
        return false;
    }
    if (paramValue(id, param) == *canonical && r->params.contains(param))
        return true;
    pushCommand(new SetParamCommand(*this, id, param, *canonical));
    return true;
}

bool GraphDocument::renameNode(NodeId id, const QString& name, QString* error)
{
    const NodeRecord* r = node(id);
    if (!r) {
        if (error)
            *error = QStringLiteral("node %1 does not exist").arg(id);
        return false;
    }
    if (!isValidNodeName(name)) {
        if (error)
            *error = nodeNameProblem(name);
        return false;
    }
    const NodeId other = findNode(name);
    if (other != kInvalidNode && other != id) {
        if (error)
            *error = QStringLiteral("a node named '%1' already exists").arg(io::quoteInput(name));
        return false;
    }
    if (r->name != name)
        pushCommand(new RenameNodeCommand(*this, id, name));
    return true;
}

bool GraphDocument::moveNodes(const QHash<NodeId, QPointF>& positions)
{
    if (positions.isEmpty())
        return false;
    bool moves = false;
    for (auto it = positions.begin(); it != positions.end(); ++it) {
        if (!node(it.key()))
            return false;
        moves = moves || !hasPosition(it.key()) || position(it.key()) != it.value();
    }
    if (moves)
        pushCommand(new MoveNodesCommand(*this, positions));
    return true;
}

int GraphDocument::addComment(const LayoutComment& comment)
{
    const int index = int(layout_.comments.size());
    pushCommand(new AddCommentCommand(*this, comment));
    return index;
}

bool GraphDocument::setComment(int index, const LayoutComment& comment)
{
    if (index < 0 || index >= layout_.comments.size())
        return false;
    if (layout_.comments[index] != comment)
        pushCommand(new SetCommentCommand(*this, index, comment));
    return true;
}

bool GraphDocument::removeComment(int index)
{
    if (index < 0 || index >= layout_.comments.size())
        return false;
    pushCommand(new RemoveCommentCommand(*this, index));
    return true;
}

bool GraphDocument::addProbe(NodeId id, const QString& port, QString* error)
{
    const NodeRecord* r = node(id);
    if (!r) {
        if (error)
            *error = QStringLiteral("cannot probe #%1.%2: node %1 does not exist").arg(id).arg(port);
        return false;
    }
    const NodeTypeInfo* t = typeOf(id);
    if (t && t->outputIndex(port) < 0) {
        if (error) {
            QStringList names;
            for (const PortSpec& p : t->outputs)
                names << p.name;
            *error = QStringLiteral("cannot probe %1: %2 (%3) has no output '%4' (outputs: %5)")
                         .arg(describePort(id, port), r->name, r->type, port,
                              names.isEmpty() ? QStringLiteral("none") : names.join(", "));
        }
        return false;
    }
    if (!hasProbe(id, port))
        pushCommand(new AddProbeCommand(*this, ProbeRef{id, port}));
    return true;
}

bool GraphDocument::removeProbe(NodeId id, const QString& port)
{
    if (!hasProbe(id, port))
        return false;
    pushCommand(new RemoveProbeCommand(*this, ProbeRef{id, port}));
    return true;
}

LinkCheck GraphDocument::canConnect(const Link& l) const
{
    // The rules of graph/link_rules.h, as the compiler checks them.
    const NodeRecord* from = node(l.fromNode);
    const NodeRecord* to = node(l.toNode);
    if (!from || !to)
        return missingNode(describePort(l.fromNode, l.fromPort), describePort(l.toNode, l.toPort), !from ? l.fromNode : l.toNode);
    const LinkEnd a{l.fromNode, from->name, from->type, typeOf(l.fromNode), l.fromPort};
    const LinkEnd b{l.toNode, to->name, to->type, typeOf(l.toNode), l.toPort};
    if (LinkCheck c = checkLinkEnds(a, b); !c.ok())
        return c;
    for (const Link& e : links_)
        if (e.toNode == l.toNode && e.toPort == l.toPort)
            return alreadyDriven(b, describePort(e.fromNode, e.fromPort), a.describe());
    if (reaches(l.toNode, l.fromNode))
        return wouldMakeCycle(a, b);
    return {};
}

bool GraphDocument::reaches(NodeId from, NodeId to) const
{
    // Outgoing edges grouped once (O(E log E)), then one depth-first walk (O(V + E)):
    // a connect on a 1000-node graph must not scan every link for every node.
    std::vector<std::pair<NodeId, NodeId>> edges;
    edges.reserve(size_t(links_.size()));
    for (const Link& l : links_)
        edges.emplace_back(l.fromNode, l.toNode);
    std::sort(edges.begin(), edges.end());
    std::vector<NodeId> stack{from};
    QSet<NodeId> seen;
    while (!stack.empty()) {
        const NodeId n = stack.back();
        stack.pop_back();
        if (n == to)
            return true;
        if (seen.contains(n))
            continue;
        seen.insert(n);
        auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(n, std::numeric_limits<NodeId>::min()));
        for (; it != edges.end() && it->first == n; ++it)
            stack.push_back(it->second);
    }
    return false;
}

const NodeRecord* GraphDocument::node(NodeId id) const
{
    auto it = nodes_.find(id);
    return it == nodes_.end() ? nullptr : &it->second;
}

NodeId GraphDocument::findNode(const QString& name) const
{
    for (const auto& [id, r] : nodes_)
        if (r.name == name)
            return id;
    return kInvalidNode;
}

QList<NodeId> GraphDocument::nodeIds() const
{
    QList<NodeId> out;
    for (const auto& [id, r] : nodes_)
        out << id;
    return out;
}

const NodeTypeInfo* GraphDocument::typeOf(NodeId id) const
{
    const NodeRecord* r = node(id);
    return r ? registry_.find(r->type) : nullptr;
}

QVariant GraphDocument::paramValue(NodeId id, const QString& param) const
{
    const NodeRecord* r = node(id);
    if (!r)
        return {};
    if (r->params.contains(param))
        return r->params.value(param);
    const NodeTypeInfo* t = typeOf(id);
    const ParamSpec* spec = t ? t->param(param) : nullptr;
    return spec ? checkParamValue(*spec, spec->defaultValue, nullptr).value_or(QVariant()) : QVariant();
}

bool GraphDocument::isValidNodeName(const QString& name)
{
    static const QRegularExpression valid(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    return name.size() <= kMaxNodeNameLength && valid.match(name).hasMatch();
}

QString GraphDocument::nodeNameProblem(const QString& name)
{
    if (isValidNodeName(name))
        return {};
    if (name.size() > kMaxNodeNameLength)
        return QStringLiteral("'%1' is not a valid node name (at most %2 characters)").arg(io::quoteInput(name, 40)).arg(kMaxNodeNameLength);
    return QStringLiteral("'%1' is not a valid node name (letters, digits, '_'; not starting with a digit)").arg(io::quoteInput(name));
}

QString GraphDocument::uniqueName(const QString& base, const QSet<QString>& reserved) const
{
    QString stem = base;
    stem.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_]")), QStringLiteral("_"));
    if (stem.isEmpty() || stem[0].isDigit())
        stem.prepend('n');
    stem.truncate(kMaxNodeNameLength - 10);   // room for the number: the name stays valid
    for (int i = 1;; ++i) {
        const QString candidate = stem + QString::number(i);
        if (findNode(candidate) == kInvalidNode && !reserved.contains(candidate))
            return candidate;
    }
}

QString GraphDocument::describePort(NodeId id, const QString& port) const
{
    const NodeRecord* r = node(id);
    return QStringLiteral("%1.%2").arg(r ? r->name : QStringLiteral("#%1").arg(id), port);
}

void GraphDocument::applyInsertNode(const NodeRecord& record)
{
    Q_ASSERT(!nodes_.count(record.id));
    nodes_[record.id] = record;
    nextId_ = std::max(nextId_, record.id + 1);
    emit nodeAdded(record.id);
    emit changed();
}

void GraphDocument::applyRemoveNode(NodeId id)
{
    Q_ASSERT(std::none_of(probes_.begin(), probes_.end(), [id](const ProbeRef& p) { return p.node == id; }));
    nodes_.erase(id);
    layout_.positions.remove(id);
    emit nodeRemoved(id);
    emit changed();
}

void GraphDocument::applyInsertLink(const Link& link, int index)
{
    if (index < 0 || index > links_.size())
        index = int(links_.size());
    links_.insert(index, link);
    emit linkAdded(link);
    emit changed();
}

void GraphDocument::applyRemoveLink(const Link& link)
{
    links_.removeOne(link);
    emit linkRemoved(link);
    emit changed();
}

void GraphDocument::applySetParam(NodeId id, const QString& param, const QVariant& valueOrInvalid)
{
    auto it = nodes_.find(id);
    if (it == nodes_.end())
        return;
    if (valueOrInvalid.isValid())
        it->second.params[param] = valueOrInvalid;
    else
        it->second.params.remove(param);
    emit paramChanged(id, param);
    emit changed();
}

bool GraphDocument::setBypassed(NodeId id, bool bypassed)
{
    const NodeRecord* r = node(id);
    if (!r || r->bypassed == bypassed)
        return false;
    pushCommand(new SetBypassCommand(*this, id, bypassed));
    return true;
}

double GraphDocument::rate() const { return rate_ > 0 ? rate_ : kDefaultGraphRate; }

bool GraphDocument::setRate(double hz, QString* error)
{
    if (!isGraphRate(hz)) {
        if (error)
            *error = QStringLiteral("%1 Hz is not a graph rate: expected %2").arg(hz).arg(graphRateRule());
        return false;
    }
    if (hasRate() && rate_ == hz)
        return false;
    pushCommand(new SetRateCommand(*this, hz));
    return true;
}

void GraphDocument::applySetRate(double hzOrZero)
{
    const double before = rate();
    rate_ = hzOrZero > 0 ? hzOrZero : 0.0;
    if (rate() != before) {
        emit rateChanged();
        emit changed();
    }
}

QString GraphDocument::sportNameProblem(const QString& sport)
{
    if (sport.isEmpty() || sport.size() > 32)
        return QStringLiteral("a sport is 1 to 32 characters");
    for (QChar c : sport)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_'))
            return QStringLiteral("a sport is lower-case letters, digits, '-' and '_' (sword, bat, golf)");
    return {};
}

bool GraphDocument::setSport(const QString& sport, QString* error)
{
    if (!sport.isEmpty()) {
        if (const QString why = sportNameProblem(sport); !why.isEmpty()) {
            if (error)
                *error = why;
            return false;
        }
    }
    if (sport == sport_)
        return false;
    pushCommand(new SetSportCommand(*this, sport));
    return true;
}

void GraphDocument::applySetSport(const QString& sportOrEmpty)
{
    if (sport_ == sportOrEmpty)
        return;
    sport_ = sportOrEmpty;
    emit sportChanged();
    emit changed();
}

void GraphDocument::applySetBypassed(NodeId id, bool bypassed)
{
    auto it = nodes_.find(id);
    if (it == nodes_.end() || it->second.bypassed == bypassed)
        return;
    it->second.bypassed = bypassed;
    emit bypassChanged(id);
    emit changed();
}

void GraphDocument::applyRename(NodeId id, const QString& name)
{
    auto it = nodes_.find(id);
    if (it == nodes_.end())
        return;
    it->second.name = name;
    emit nodeRenamed(id);
}

void GraphDocument::applySetPosition(NodeId id, std::optional<QPointF> pos)
{
    if (pos) {
        Q_ASSERT(node(id));
        layout_.positions[id] = *pos;
    } else if (!layout_.positions.remove(id)) {
        return;
    }
    emit nodeMoved(id);
    emit layoutChanged();
}

void GraphDocument::applyInsertComment(int index, const LayoutComment& comment)
{
    Q_ASSERT(index >= 0 && index <= layout_.comments.size());
    layout_.comments.insert(index, comment);
    emit commentAdded(index);
    emit layoutChanged();
}

void GraphDocument::applySetComment(int index, const LayoutComment& comment)
{
    Q_ASSERT(index >= 0 && index < layout_.comments.size());
    layout_.comments[index] = comment;
    emit commentChanged(index);
    emit layoutChanged();
}

void GraphDocument::applyRemoveComment(int index)
{
    Q_ASSERT(index >= 0 && index < layout_.comments.size());
    layout_.comments.removeAt(index);
    emit commentRemoved(index);
    emit layoutChanged();
}

bool GraphDocument::applyInsertProbe(const ProbeRef& probe, int index)
{
    Q_ASSERT(node(probe.node));
    if (probes_.contains(probe))
        return false;
    if (index < 0 || index > probes_.size())
        index = int(probes_.size());
    probes_.insert(index, probe);
    emit probeAdded(probe.node, probe.port);
    emit changed();
    return true;
}

void GraphDocument::applyRemoveProbe(const ProbeRef& which)
{
    const ProbeRef probe = which;   // `which` may refer into probes_
    if (!probes_.removeOne(probe))
        return;
    emit probeRemoved(probe.node, probe.port);
    emit changed();
}

void GraphDocument::clear()
{
    if (gestureMacroOpen_) {   // a gesture's scope may still be open: it ends on an empty stack
        gestureMacroOpen_ = false;
        undo_.endMacro();
    }
    undo_.clear();
    applySetRate(0);
    applySetSport({});
    while (!probes_.isEmpty())
        applyRemoveProbe(probes_.last());
    while (!layout_.comments.isEmpty())
        applyRemoveComment(int(layout_.comments.size()) - 1);
    while (!layout_.subnetworks.isEmpty())
        applyRemoveSubnetwork(layout_.subnetworks.last().id);
    const QList<Link> links = links_;
    for (const Link& l : links)
        applyRemoveLink(l);
    for (NodeId id : nodeIds())
        applyRemoveNode(id);   // drops positions
    nextId_ = 1;
    emit documentReset();
}

} // namespace kg
