#include "graph_file.h"

#include "file_paths.h"
#include "graph_rate.h"
#include "subnetwork_file.h"

#include "io/bounded_file.h"

#include "json_file.h"

#include "node_registry.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSet>

#include <algorithm>
#include <cmath>

namespace kg {

QString GraphFileIssue::text() const { return QStringLiteral("%1: %2: %3").arg(file, jsonPath, message); }

QString GraphLoadResult::errorText() const
{
    QStringList lines;
    for (const GraphFileIssue& e : errors)
        lines << e.text();
    return lines.join('\n');
}

namespace {


class Loader {
public:
    Loader(const QString& file, GraphDocument& doc, const GraphReadOptions& options)
        : file_(file), doc_(doc), options_(options)
    {
    }

    GraphLoadResult run(const QByteArray& json)
    {
        doc_.clear();
        QJsonDocument jd;
        QString syntax;
        if (!parseJson(json, &jd, &syntax)) {
            error("$", syntax);
            return finish();
        }
        if (!jd.isObject()) {
            error("$", QStringLiteral("expected a JSON object"));
            return finish();
        }
        return run(jd.object());
    }

    GraphLoadResult run(const QJsonObject& root)
    {
        doc_.clear();
        if (root.value("format").toString() != QLatin1String("kinegraph-graph")) {
            error("$.format", QStringLiteral("expected \"kinegraph-graph\"; this is not a Kinegraph graph file"));
            return finish();
        }
        const QJsonValue version = root.value("version");
        const double v = version.toDouble();
        if (!version.isDouble() || v < 1 || v != std::floor(v)) {
            error("$.version", QStringLiteral("expected a positive integer format version"));
            return finish();
        }
        if (v > kGraphFormatVersion) {
            error("$.version", QStringLiteral("written by a newer Kinegraph (graph format version %1; this build reads "
                                              "up to version %2): update Kinegraph to open it")
                                   .arg(v, 0, 'f', 0)
                                   .arg(kGraphFormatVersion));
            return finish();
        }
        if (root.contains("rate")) {
            const QJsonValue rate = root.value("rate");
            if (!rate.isDouble() || !isGraphRate(rate.toDouble())) {
                error("$.rate", QStringLiteral("expected the graph rate, %1").arg(graphRateRule()));
                return finish();
            }
            doc_.applySetRate(rate.toDouble());
        }
        if (root.contains("sport")) {
            const QJsonValue sport = root.value("sport");
            const QString why = sport.isString() ? GraphDocument::sportNameProblem(sport.toString())
                                                 : QStringLiteral("expected a string");
            if (!why.isEmpty()) {
                error("$.sport", QStringLiteral("%1 (%2)").arg(why, io::quoteInput(sport.toVariant().toString())));
                return finish();
            }
            doc_.applySetSport(sport.toString());
        }
        readNodes(root.value("nodes"));
        if (result_.errors.isEmpty())
            readLinks(root.value("links"));
        if (result_.errors.isEmpty())
            readLayout(root.value("layout"));
        return finish();
    }

private:
    void error(const QString& path, const QString& message) { result_.errors.append({file_, path, message}); }
    void warning(const QString& path, const QString& message) { result_.warnings.append({file_, path, message}); }

    GraphLoadResult finish()
    {
        result_.ok = result_.errors.isEmpty();
        // Either way the undo stack ends empty and clean: a loaded file is saved state.
        if (!result_.ok)
            doc_.clear();
        else
            doc_.undoStack()->clear();
        return result_;
    }

    void readNodes(const QJsonValue& v)
    {
        if (!v.isArray()) {
            error("$.nodes", QStringLiteral("expected an array of nodes"));
            return;
        }
        const QJsonArray nodes = v.toArray();
        QSet<QString> names;
        // Names the file gives explicitly: a generated name must not take one of them
        // before the node that owns it is read.
        QSet<QString> explicitNames;
        for (const QJsonValue& n : nodes)
            if (n.toObject().value("name").isString())
                explicitNames.insert(n.toObject().value("name").toString());
        for (int i = 0; i < nodes.size(); ++i) {
            const QString path = QStringLiteral("$.nodes[%1]").arg(i);
            if (!nodes[i].isObject()) {
                error(path, QStringLiteral("expected a node object"));
                continue;
            }
            readNode(path, nodes[i].toObject(), explicitNames, names);
        }
    }

    // One node of $.nodes at `path`; an error skips it (said with its JSON path).
    void readNode(const QString& path, const QJsonObject& n, const QSet<QString>& explicitNames, QSet<QString>& names)
    {
        NodeRecord r;
        const QJsonValue id = n.value("id");
        if (!id.isDouble() || id.toDouble() != double(id.toInt()) || id.toInt() < 1) {
            error(path + ".id", QStringLiteral("expected a positive integer id"));
            return;
        }
        r.id = id.toInt();
        if (doc_.node(r.id)) {
            error(path + ".id", QStringLiteral("id %1 is used by another node").arg(r.id));
            return;
        }
        if (!n.value("type").isString() || n.value("type").toString().isEmpty()) {
            error(path + ".type", QStringLiteral("expected a node type name"));
            return;
        }
        r.type = n.value("type").toString();
        const QJsonValue name = n.value("name");
        if (!name.isUndefined() && !name.isString()) {
            error(path + ".name", QStringLiteral("expected a node name"));
            return;
        }
        r.name = name.toString();
        if (r.name.isEmpty()) {
            r.name = doc_.uniqueName(r.type.section('.', -1), explicitNames);
        } else if (!GraphDocument::isValidNodeName(r.name)) {
            error(path + ".name", GraphDocument::nodeNameProblem(r.name));
            return;
        }
        if (names.contains(r.name)) {
            error(path + ".name", QStringLiteral("name '%1' is used by another node").arg(r.name));
            return;
        }
        names.insert(r.name);
        const NodeTypeInfo* t = doc_.registry().find(r.type);
        if (!t && options_.refuseUnknownTypes) {
            error(path + ".type", QStringLiteral("unknown node type '%1' (is its plugin loaded?)").arg(io::quoteInput(r.type)));
            return;
        }
        if (!t)
            warning(path + ".type", QStringLiteral("unknown node type '%1' (is its plugin loaded?); node kept, graph "
                                                   "will not run until the type is available")
                                        .arg(io::quoteInput(r.type)));
        const QJsonValue params = n.value("params");
        if (!params.isUndefined() && !params.isObject()) {
            error(path + ".params", QStringLiteral("expected an object of parameter values"));
            return;
        }
        const QJsonValue typeVersion = n.value("typeVersion");
        if (!typeVersion.isUndefined()
            && (!typeVersion.isDouble() || typeVersion.toDouble() != double(typeVersion.toInt())
                || typeVersion.toInt() < 1)) {
            error(path + ".typeVersion", QStringLiteral("expected a positive integer type version"));
            return;
        }
        r.typeVersion = typeVersion.isUndefined() ? 1 : typeVersion.toInt();
        const QJsonValue bypass = n.value("bypass");
        if (!bypass.isUndefined() && !bypass.isBool()) {
            error(path + ".bypass", QStringLiteral("expected true or false"));
            return;
        }
        r.bypassed = bypass.toBool(false);
        QVariantMap values = params.toObject().toVariantMap();
        if (t && !upgrade(path, r, *t, values))
            return;
        readParams(path, r, t, values);
        doc_.applyInsertNode(r);
    }

    // The node's parameter values into r.params: each checked against its ParamSpec
    // (kept as written for an unknown type); an unknown name is a warning.
    void readParams(const QString& path, NodeRecord& r, const NodeTypeInfo* t, const QVariantMap& values)
    {
        for (auto it = values.cbegin(); it != values.cend(); ++it) {
            const QString ppath = path + ".params." + io::quoteInput(it.key());
            const ParamSpec* spec = t ? t->param(it.key()) : nullptr;
            if (!t) {
                r.params[it.key()] = it.value();   // kept as written
                continue;
            }
            if (!spec) {
                warning(ppath, QStringLiteral("%1 has no parameter '%2'; ignored").arg(r.type, io::quoteInput(it.key())));
                continue;
            }
            QString why;
            if (!checkParamJsonType(*spec, it.value(), &why)) {
                error(ppath, why);
                continue;
            }
            const auto canonical = checkParamValue(*spec, it.value(), &why);
            if (!canonical) {
                error(ppath, why);
                continue;
            }
            r.params[it.key()] = *canonical;
        }
    }

    // Brings the parameters of a node saved with an older version of its type to the
    // registered version, before they are checked against the current ParamSpecs.
    // A newer version than registered is refused: its parameters may mean something
    // this build does not know.
    bool upgrade(const QString& path, NodeRecord& r, const NodeTypeInfo& t, QVariantMap& values)
    {
        const int from = r.typeVersion;
        r.typeVersion = t.version;
        if (from > t.version) {
            error(path + ".typeVersion",
                  QStringLiteral("node %1 (%2) was saved with type version %3, but this build has version %4 of %2: "
                                 "update Kinegraph (or the plugin that provides %2) to open it")
                      .arg(r.name, r.type)
                      .arg(from)
                      .arg(t.version));
            return false;
        }
        if (from == t.version || !t.upgrade)
            return true;
        QString why;
        if (!t.upgrade(from, values, &why)) {
            error(path + ".params", QStringLiteral("node %1 (%2): cannot upgrade its parameters from type version %3 "
                                                   "to %4: %5")
                                        .arg(r.name, r.type)
                                        .arg(from)
                                        .arg(t.version)
                                        .arg(why.isEmpty() ? QStringLiteral("no reason given") : why));
            return false;
        }
        return true;
    }

    bool readEnd(const QJsonValue& v, const QString& path, NodeId* node, QString* port)
    {
        if (!v.isObject()) {
            error(path, QStringLiteral("expected {\"node\": id, \"port\": name}"));
            return false;
        }
        const QJsonObject o = v.toObject();
        if (!o.value("node").isDouble()) {
            error(path + ".node", QStringLiteral("expected a node id"));
            return false;
        }
        if (!doc_.node(o.value("node").toInt())) {
            error(path + ".node", QStringLiteral("no node with id %1").arg(o.value("node").toVariant().toString()));
            return false;
        }
        if (!o.value("port").isString()) {
            error(path + ".port", QStringLiteral("expected a port name"));
            return false;
        }
        *node = o.value("node").toInt();
        *port = o.value("port").toString();
        return true;
    }

    void readLinks(const QJsonValue& v)
    {
        if (v.isUndefined())
            return;
        if (!v.isArray()) {
            error("$.links", QStringLiteral("expected an array of links"));
            return;
        }
        const QJsonArray links = v.toArray();
        for (int i = 0; i < links.size(); ++i) {
            const QString path = QStringLiteral("$.links[%1]").arg(i);
            const QJsonObject o = links[i].toObject();
            Link l;
            if (!links[i].isObject()) {
                error(path, QStringLiteral("expected a link object"));
                continue;
            }
            if (!readEnd(o.value("from"), path + ".from", &l.fromNode, &l.fromPort)
                || !readEnd(o.value("to"), path + ".to", &l.toNode, &l.toPort))
                continue;
            // Links touching a node of unknown type are kept unchecked (nothing to check
            // against); the compiler refuses the graph until the type is there.
            if (doc_.typeOf(l.fromNode) && doc_.typeOf(l.toNode)) {
                const LinkCheck c = doc_.canConnect(l);
                if (!c.ok()) {
                    error(path, QStringLiteral("%1: %2").arg(linkErrorName(c.error), c.message));
                    continue;
                }
            } else if (doc_.links().contains(l)) {
                error(path, QStringLiteral("duplicate link"));
                continue;
            }
            doc_.applyInsertLink(l);
        }
    }

    void readLayout(const QJsonValue& v)
    {
        if (v.isUndefined())
            return;
        if (!v.isObject()) {
            error("$.layout", QStringLiteral("expected an object"));
            return;
        }
        const QJsonObject lo = v.toObject();
        if (lo.contains("nodes") && !lo.value("nodes").isObject()) {
            error("$.layout.nodes", QStringLiteral("expected an object of node positions"));
            return;
        }
        if (lo.contains("comments") && !lo.value("comments").isArray()) {
            error("$.layout.comments", QStringLiteral("expected an array of comments"));
            return;
        }
        const QJsonObject nodes = lo.value("nodes").toObject();
        for (auto it = nodes.begin(); it != nodes.end(); ++it) {
            const QString path = QStringLiteral("$.layout.nodes.%1").arg(io::quoteInput(it.key()));
            bool ok = false;
            const NodeId id = it.key().toInt(&ok);
            const QJsonArray xy = it.value().toArray();
            if (!ok || !doc_.node(id)) {
                warning(path, QStringLiteral("position of a node that does not exist; ignored"));
                continue;
            }
            if (xy.size() != 2 || !xy[0].isDouble() || !xy[1].isDouble()) {
                error(path, QStringLiteral("expected [x, y]"));
                continue;
            }
            doc_.applySetPosition(id, QPointF(xy[0].toDouble(), xy[1].toDouble()));
        }
        QList<SubnetworkFileIssue> subnetIssues;
        readSubnetworks(lo.value("subnetworks"), doc_, &subnetIssues);
        for (const SubnetworkFileIssue& e : subnetIssues)
            error(e.jsonPath, e.message);
        if (lo.contains("probes") && !lo.value("probes").isArray()) {
            error("$.layout.probes", QStringLiteral("expected an array of probes"));
            return;
        }
        const QJsonArray probes = lo.value("probes").toArray();
        for (int i = 0; i < probes.size(); ++i) {
            const QString path = QStringLiteral("$.layout.probes[%1]").arg(i);
            const QJsonObject o = probes[i].toObject();
            if (!o.value("node").isDouble() || !o.value("port").isString()) {
                error(path, QStringLiteral("expected {\"node\": id, \"port\": \"name\"}"));
                continue;
            }
            const NodeId id = o.value("node").toInt();
            const QString port = o.value("port").toString();
            if (!doc_.node(id)) {
                warning(path, QStringLiteral("probe on node %1, which does not exist; ignored").arg(id));
                continue;
            }
            // A port the type does not have (yet: a plugin not loaded) is kept, as
            // unknown node types are; runners report it when they tap it.
            const NodeTypeInfo* t = doc_.typeOf(id);
            if (t && t->outputIndex(port) < 0)
                warning(path, QStringLiteral("node %1 (%2) has no output '%3'").arg(id).arg(doc_.node(id)->name, io::quoteInput(port)));
            doc_.applyInsertProbe({id, port});   // a port listed twice is kept once
        }
        const QJsonArray comments = lo.value("comments").toArray();
        for (int i = 0; i < comments.size(); ++i) {
            const QString path = QStringLiteral("$.layout.comments[%1]").arg(i);
            const QJsonObject c = comments[i].toObject();
            const QJsonArray r = c.value("rect").toArray();
            const bool numbers = std::all_of(r.begin(), r.end(), [](const QJsonValue& x) { return x.isDouble(); });
            if (!c.value("text").isString() || r.size() != 4 || !numbers) {
                error(path, QStringLiteral("expected {\"text\": \"...\", \"rect\": [x, y, w, h]}"));
                continue;
            }
            doc_.applyInsertComment(int(doc_.comments().size()),
                                    {c.value("text").toString(),
                                     QRectF(r[0].toDouble(), r[1].toDouble(), r[2].toDouble(), r[3].toDouble())});
        }
    }

    QString file_;
    GraphDocument& doc_;
    GraphReadOptions options_;
    GraphLoadResult result_;
};

} // namespace

GraphLoadResult loadGraphFromJson(const QByteArray& json, const QString& fileName, GraphDocument& doc,
                                  const GraphReadOptions& options)
{
    return Loader(fileName, doc, options).run(json);
}

GraphLoadResult loadGraphFromObject(const QJsonObject& root, const QString& fileName, GraphDocument& doc,
                                    const GraphReadOptions& options)
{
    return Loader(fileName, doc, options).run(root);
}

GraphLoadResult loadGraph(const QString& path, GraphDocument& doc, const GraphReadOptions& options)
{
    QByteArray bytes;
    QString why;
    if (!io::readBoundedFile(path, io::FileKind::Graph, &bytes, &why)) {
        doc.clear();
        GraphLoadResult r;
        r.errors.append({path, "$", why.mid(path.size() + 2)});   // the error names the file itself
        return r;
    }
    GraphLoadResult r = loadGraphFromJson(bytes, path, doc, options);
    if (r.ok)
        doc.setBaseDirectory(QFileInfo(path).absolutePath());
    return r;
}

QJsonObject graphToJsonObject(const GraphDocument& doc, const QList<NodeId>& which, GraphParts parts)
{
    QList<NodeId> ids;
    for (NodeId id : which)
        if (doc.node(id) && !ids.contains(id))
            ids << id;
    std::sort(ids.begin(), ids.end());
    const QSet<NodeId> chosen(ids.begin(), ids.end());
    QJsonArray nodes;
    for (NodeId id : ids) {
        const NodeRecord* r = doc.node(id);
        const NodeTypeInfo* t = doc.typeOf(id);
        QJsonObject params;
        for (auto it = r->params.begin(); it != r->params.end(); ++it) {
            const ParamSpec* spec = t ? t->param(it.key()) : nullptr;
            params[it.key()] = spec ? paramToJson(*spec, it.value()) : QJsonValue::fromVariant(it.value());
        }
        QJsonObject n{{"id", id}, {"type", r->type}, {"name", r->name}};
        // Version 1 is left out, so files of unversioned types read as before.
        const int typeVersion = t ? t->version : r->typeVersion;
        if (typeVersion != 1)
            n["typeVersion"] = typeVersion;
        if (!params.isEmpty())
            n["params"] = params;
        if (r->bypassed)
            n["bypass"] = true;   // left out when false, so files read as before
        nodes.append(n);
    }
    QJsonArray links;
    for (const Link& l : doc.links())
        if (chosen.contains(l.fromNode) && chosen.contains(l.toNode))
            links.append(QJsonObject{{"from", QJsonObject{{"node", l.fromNode}, {"port", l.fromPort}}},
                                     {"to", QJsonObject{{"node", l.toNode}, {"port", l.toPort}}}});
    QJsonObject positions;
    for (NodeId id : ids)
        if (doc.hasPosition(id)) {
            const QPointF p = doc.position(id);
            positions[QString::number(id)] = QJsonArray{p.x(), p.y()};
        }
    QJsonObject layoutJson{{"nodes", positions}};
    if (parts == GraphParts::WholeDocument) {
        QJsonArray comments;
        for (const LayoutComment& c : doc.comments())
            comments.append(QJsonObject{{"text", c.text},
                                        {"rect", QJsonArray{c.rect.x(), c.rect.y(), c.rect.width(), c.rect.height()}}});
        layoutJson["comments"] = comments;
        QJsonArray probes;
        for (const ProbeRef& pr : doc.probes())
            if (chosen.contains(pr.node))
                probes.append(QJsonObject{{"node", pr.node}, {"port", pr.port}});
        if (!probes.isEmpty())
            layoutJson["probes"] = probes;
        const QJsonArray subnets = subnetworksToJson(doc, chosen);
        if (!subnets.isEmpty())
            layoutJson["subnetworks"] = subnets;   // left out when none, so files read as before
    }
    QJsonObject root{{"format", "kinegraph-graph"},
                     {"version", kGraphFormatVersion},
                     {"nodes", nodes},
                     {"links", links},
                     {"layout", layoutJson}};
    if (parts == GraphParts::WholeDocument && doc.hasRate())
        root["rate"] = doc.rate();
    if (parts == GraphParts::WholeDocument && !doc.sport().isEmpty())
        root["sport"] = doc.sport();
    return root;
}

QByteArray graphToJson(const GraphDocument& doc)
{
    return QJsonDocument(graphToJsonObject(doc, doc.nodeIds(), GraphParts::WholeDocument)).toJson(QJsonDocument::Indented);
}

bool saveGraph(const QString& path, GraphDocument& doc, QString* error, int* rebased)
{
    const QString folder = QFileInfo(path).absolutePath();
    const bool moves = QDir::cleanPath(folder) != QDir::cleanPath(QFileInfo(doc.baseDirectory()).absoluteFilePath())
                       || doc.baseDirectory().isEmpty();
    const QList<FilePathRebase> rebases = moves ? filePathRebases(doc, folder) : QList<FilePathRebase>{};
    QJsonObject root = graphToJsonObject(doc, doc.nodeIds(), GraphParts::WholeDocument);
    if (!rebases.isEmpty()) {
        QJsonArray nodes = root.value("nodes").toArray();
        for (QJsonValueRef n : nodes) {
            QJsonObject o = n.toObject();
            const NodeId id = NodeId(o.value("id").toInt());
            QJsonObject params = o.value("params").toObject();
            bool touched = false;
            for (const FilePathRebase& r : rebases)
                if (r.node == id) {
                    params[r.param] = r.to;
                    touched = true;
                }
            if (!touched)
                continue;
            o["params"] = params;
            n = o;
        }
        root["nodes"] = nodes;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    f.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
    if (!f.commit()) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    applyFilePathRebases(doc, rebases);
    doc.setBaseDirectory(folder);
    doc.undoStack()->setClean();
    if (rebased)
        *rebased = int(rebases.size());
    return true;
}

} // namespace kg
