#include "subnetwork_file.h"

#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace kg {

namespace {

bool isPositiveInteger(const QJsonValue& v)
{
    return v.isDouble() && v.toDouble() >= 1 && v.toDouble() == std::floor(v.toDouble()) && v.toDouble() < 2147483647.0;
}

} // namespace

QJsonArray subnetworksToJson(const GraphDocument& doc, const QSet<NodeId>& chosen)
{
    QJsonArray out;
    for (const LayoutSubnetwork& s : doc.subnetworks()) {
        QJsonArray members;
        for (NodeId id : s.members)
            if (chosen.contains(id))
                members.append(id);
        if (members.isEmpty())
            continue;
        out.append(QJsonObject{{"id", s.id},
                               {"name", s.name},
                               {"members", members},
                               {"position", QJsonArray{s.position.x(), s.position.y()}}});
    }
    return out;
}

void readSubnetworks(const QJsonValue& value, GraphDocument& doc, QList<SubnetworkFileIssue>* errors)
{
    const QString base = QStringLiteral("$.layout.subnetworks");
    if (value.isUndefined())
        return;
    if (!value.isArray()) {
        errors->append({base, QStringLiteral("expected an array of subnetworks")});
        return;
    }
    const QJsonArray list = value.toArray();
    for (int i = 0; i < list.size(); ++i) {
        const QString path = QStringLiteral("%1[%2]").arg(base).arg(i);
        if (!list[i].isObject()) {
            errors->append({path, QStringLiteral("expected {\"id\": n, \"name\": \"...\", \"members\": [ids], \"position\": [x, y]}")});
            continue;
        }
        const QJsonObject o = list[i].toObject();
        if (!isPositiveInteger(o.value("id"))) {
            errors->append({path + ".id", QStringLiteral("expected a positive integer id")});
            continue;
        }
        LayoutSubnetwork s;
        s.id = o.value("id").toInt();
        if (doc.subnetwork(s.id)) {
            errors->append({path + ".id", QStringLiteral("id %1 is used by another subnetwork").arg(s.id)});
            continue;
        }
        if (!o.value("name").isString()) {
            errors->append({path + ".name", QStringLiteral("expected the subnetwork's name")});
            continue;
        }
        s.name = o.value("name").toString();
        const QJsonArray xy = o.value("position").toArray();
        if (xy.size() != 2 || !xy[0].isDouble() || !xy[1].isDouble()) {
            errors->append({path + ".position", QStringLiteral("expected [x, y]")});
            continue;
        }
        s.position = QPointF(xy[0].toDouble(), xy[1].toDouble());
        const QJsonValue members = o.value("members");
        if (!members.isArray() || members.toArray().isEmpty()) {
            errors->append({path + ".members", QStringLiteral("expected a non-empty array of node ids")});
            continue;
        }
        const QJsonArray ids = members.toArray();
        bool ok = true;
        for (int j = 0; j < ids.size() && ok; ++j) {
            const QString mpath = QStringLiteral("%1.members[%2]").arg(path).arg(j);
            ok = false;
            if (!isPositiveInteger(ids[j])) {
                errors->append({mpath, QStringLiteral("expected a node id")});
                continue;
            }
            const NodeId id = ids[j].toInt();
            const NodeRecord* r = doc.node(id);
            if (!r) {
                errors->append({mpath, QStringLiteral("no node with id %1").arg(id)});
                continue;
            }
            if (s.members.contains(id)) {
                errors->append({mpath, QStringLiteral("node %1 (%2) is listed twice").arg(id).arg(r->name)});
                continue;
            }
            if (const int other = doc.subnetworkOf(id)) {
                errors->append({mpath, QStringLiteral("node %1 (%2) is already in subnetwork %3 ('%4'); a node is in "
                                                      "at most one")
                                           .arg(id)
                                           .arg(r->name)
                                           .arg(other)
                                           .arg(doc.subnetwork(other)->name)});
                continue;
            }
            s.members.append(id);
            ok = true;
        }
        if (!ok)
            continue;
        std::sort(s.members.begin(), s.members.end());
        doc.applyInsertSubnetwork(s);
    }
}

} // namespace kg
