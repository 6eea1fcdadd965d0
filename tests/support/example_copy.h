// An example graph copied into a test's folder, as a graph might arrive from someone
// else: its relative file parameters made absolute (they name the example's takes,
// sets and models), each node's parameters passed through `edit` (by node type), and
// saved as `name` in `dir`. Returns the path, or empty when the example cannot be
// read or the copy written. Plus the byte helpers the file-safety suites share.
// Needs KG_SOURCE_DIR. Control (test) thread.
#pragma once

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTemporaryDir>

#include <functional>

namespace kg::test {

using ParamEdit = std::function<void(const QString& type, QJsonObject& params)>;

inline QString copyExampleGraph(const QTemporaryDir& dir, const QString& example, const QString& name, const ParamEdit& edit,
                                const std::function<void(QJsonArray& nodes, QJsonArray& links)>& extend = {})
{
    const QString folder = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/");
    QFile in(folder + example);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray nodes;
    for (const QJsonValue& v : root["nodes"].toArray()) {
        QJsonObject n = v.toObject();
        QJsonObject params = n["params"].toObject();
        for (const QString& k : params.keys())
            if (params[k].toString().startsWith(QLatin1String("../")))
                params[k] = folder + params[k].toString();
        if (edit)
            edit(n["type"].toString(), params);
        n["params"] = params;
        nodes.append(n);
    }
    QJsonArray links = root["links"].toArray();
    if (extend)
        extend(nodes, links);
    root["nodes"] = nodes;
    root["links"] = links;
    const QString path = dir.filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    out.write(QJsonDocument(root).toJson());
    return path;
}

inline QByteArray readFileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline bool writeFileBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

} // namespace kg::test
