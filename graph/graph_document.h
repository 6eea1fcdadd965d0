// The edit model of a graph, the one model an editor edits: nodes (id, type, name,
// parameter values), links, the editor layout (node positions, comment boxes) and
// the probes saved with the graph.
//
// Thread: control (GUI) thread only; not thread-safe. Every user edit is an undoable
// command on undoStack(); the apply* methods are the raw, non-undoable edits the
// commands and the file loader are built from (they bypass the undo stack, so they
// do not mark the document unsaved). Because every user edit is on the stack,
// undoStack()->isClean() is the document's saved state: loading clears the stack,
// saving marks it clean (graph_file.h).
//
// Undo steps are made by construction, never by merging: each undoable edit is one
// step, and a gesture -- beginGesture(text) .. endGesture(), or a Gesture scope --
// makes every edit between the two one step (a slider drag, a drag of a selection
// from press to release, add-and-connect, paste). Gestures nest (the outermost makes
// the step); a gesture with no edit pushes nothing. Two drags are two steps. Edits
// are validated here only (setParam checks the value against the type's spec).
//
// Signals fire after each change. changed() fires for any change that can affect the
// compiled plan: nodes, links, parameters, and probes (a probe is a plan tap). It
// does NOT fire for positions, comments and subnetworks (layoutChanged()), nor for
// renames: moving or grouping nodes never recompiles.
#pragma once

#include "editor_layout.h"
#include "link_rules.h"
#include "node.h"

#include <QList>
#include <QObject>
#include <QSet>
#include <QStringList>
#include <QUndoStack>

#include <map>
#include <optional>

namespace kg {

class NodeRegistry;

struct NodeRecord {
    NodeId id = kInvalidNode;
    QString type;
    QString name;          // unique in the document, e.g. "muladd1"
    QVariantMap params;    // values set by the user, canonical form; absent = default
    // The type version `params` are in. For a registered type it is the registered
    // version (older files are upgraded on load); for an unknown type (plugin not
    // loaded) it is the version the file gave, kept so saving round-trips.
    int typeVersion = 1;
    // Bypassed: the node does not run; each output passes on the node's first input
    // of the same type, or holds its type's default (a DCC's bypass flag).
    bool bypassed = false;
};

struct Link {
    NodeId fromNode = kInvalidNode;
    QString fromPort;      // an output of fromNode
    NodeId toNode = kInvalidNode;
    QString toPort;        // an input of toNode

    bool operator==(const Link&) const = default;
};

class GraphDocument : public QObject {
    Q_OBJECT
public:
    explicit GraphDocument(const NodeRegistry& registry, QObject* parent = nullptr);
    ~GraphDocument() override;

    const NodeRegistry& registry() const { return registry_; }
    QUndoStack* undoStack() { return &undo_; }
    const QUndoStack* undoStack() const { return &undo_; }

    // ---- gestures (see above) --------------------------------------------------
    void beginGesture(const QString& text);
    void endGesture();
    bool inGesture() const { return gestureDepth_ > 0; }
    class Gesture {   // RAII: begins in the constructor, ends in the destructor
    public:
        Gesture(GraphDocument& doc, const QString& text) : doc_(doc) { doc_.beginGesture(text); }
        ~Gesture() { doc_.endGesture(); }
        Gesture(const Gesture&) = delete;
        Gesture& operator=(const Gesture&) = delete;

    private:
        GraphDocument& doc_;
    };
    // Pushes a command built outside the document (graph_fragment.h's paste) as the
    // document's own edits are pushed: into the open gesture, if any. Takes ownership.
    void pushCommand(QUndoCommand* command);

    // ---- undoable edits --------------------------------------------------------
    // Returns the new node's id, or kInvalidNode (and *error) for an unknown type or
    // a name already taken. An empty name gets a unique one from the type.
    NodeId addNode(const QString& type, const QString& name = {}, QString* error = nullptr);
    bool removeNode(NodeId id);   // also removes its links (restored on undo)
    LinkCheck connectPorts(const Link& link);
    bool disconnectPorts(const Link& link);
    bool setParam(NodeId id, const QString& param, const QVariant& value, QString* error = nullptr);
    bool renameNode(NodeId id, const QString& name, QString* error = nullptr);
    // One undo step; false when the node does not exist or already is so.
    bool setBypassed(NodeId id, bool bypassed);
    // The graph rate the file saves (graph_rate.h), one undo step ("Graph rate 120
    // Hz"). False (nothing pushed) when it is not a graph rate (*error says so) or
    // is the rate already in effect.
    bool setRate(double hz, QString* error = nullptr);
    // The sport the graph declares it is for (the file's "sport": nodes check their
    // files against it, graph_context.h), one undo step ("Graph sport golf"); empty
    // declares none. False (nothing pushed) when it is not a sport name
    // (sportNameProblem) or is the sport already declared.
    bool setSport(const QString& sport, QString* error = nullptr);
    // Empty when `sport` can be a graph's sport: 1 to 32 lower-case ASCII letters,
    // digits, '-' or '_' (the names fit's sports use: sword, bat, golf).
    static QString sportNameProblem(const QString& sport);
    // Swaps the node's type in one undo step ("Replace <name> with <type>"). The node
    // keeps its id, name, position, bypass flag and every link; it gets newType at
    // its registered version; it keeps each parameter the new type declares whose
    // value the new ParamSpec accepts (others are dropped) and each probe on an
    // output the new type has with the same value type (others are removed). Refused
    // (false, *error naming the node and the wired port that does not fit) unless
    // newType is one of replacementTypes(id). Signals as a remove and an add of the
    // same id: linkRemoved and probeRemoved for the node's links and probes,
    // nodeRemoved(id), nodeAdded(id), nodeMoved(id) when it has a position, then
    // linkAdded and probeAdded for the links and the probes it keeps, and changed().
    // Links and probes keep their places in links() and probes(); undo restores the
    // old type, version, parameters, links and probes exactly.
    bool replaceNode(NodeId id, const QString& newType, QString* error = nullptr);

    // Layout and probes. Each is one undo step; nothing is pushed when the edit
    // changes nothing or is refused.
    // New positions for a set of nodes (a drag: the canvas commits it once, on release).
    // False (nothing moved) when `positions` is empty or names a node the document
    // does not have.
    bool moveNodes(const QHash<NodeId, QPointF>& positions);
    int addComment(const LayoutComment& comment);   // its index (appended last)
    // False for a bad index. (A resize drag is one gesture.)
    bool setComment(int index, const LayoutComment& comment);
    bool removeComment(int index);                  // later comments move down one
    // Probes an output port. False with *error ("name.port ...") when the node does
    // not exist or its type has no such output. A node of unknown type (plugin not
    // loaded) takes any port name: it is kept for round-trip, and runners skip it.
    // A port already probed stays where it is (true, nothing pushed).
    bool addProbe(NodeId node, const QString& port, QString* error = nullptr);
    bool removeProbe(NodeId node, const QString& port);   // false when not probed

    // ---- queries ---------------------------------------------------------------
    LinkCheck canConnect(const Link& link) const;
    const NodeRecord* node(NodeId id) const;
    NodeId findNode(const QString& name) const;          // kInvalidNode if none
    QList<NodeId> nodeIds() const;                       // ascending
    const QList<Link>& links() const { return links_; }
    const NodeTypeInfo* typeOf(NodeId id) const;         // nullptr for an unknown type
    // The parameter value in effect (set value or the declared default).
    QVariant paramValue(NodeId id, const QString& param) const;
    // The registered types (sorted; the node's own excluded) that can take all of the
    // node's current wires: for each linked input an input of the same name and value
    // type, for each linked output an output of the same name and value type. Empty
    // for an unknown node or one whose type is not registered.
    QStringList replacementTypes(NodeId id) const;
    // base + the first number that makes a name no node (and nothing in `reserved`) has.
    QString uniqueName(const QString& base, const QSet<QString>& reserved = {}) const;
    // Letters, digits and '_', not starting with a digit, at most kMaxNodeNameLength
    // characters: what --set/--probe can address and a summary prints whole.
    static constexpr int kMaxNodeNameLength = 64;
    static bool isValidNodeName(const QString& name);
    // Why `name` is not a valid node name, the name quoted short; empty when it is.
    static QString nodeNameProblem(const QString& name);
    QString describePort(NodeId id, const QString& port) const;   // "name.port"
    NodeId nextId() const { return nextId_; }
    // The graph rate in Hz: the one the file gave or the user set, else
    // kDefaultGraphRate. hasRate(): one was given (saved only then, so a file without
    // "rate" reads and writes as before).
    double rate() const;
    bool hasRate() const { return rate_ > 0; }
    const QString& sport() const { return sport_; }
    // Folder that relative file parameters are resolved against: the graph file's
    // folder once loaded or saved; empty (the working directory) for a new graph.
    QString baseDirectory() const { return baseDirectory_; }
    void setBaseDirectory(const QString& dir) { baseDirectory_ = dir; }

    const EditorLayout& layout() const { return layout_; }
    bool hasPosition(NodeId id) const { return layout_.positions.contains(id); }
    QPointF position(NodeId id) const { return layout_.positions.value(id); }   // (0,0) if none
    const QList<LayoutComment>& comments() const { return layout_.comments; }
    // Subnetworks (editor_layout.h; document_subnetworks.cpp): layout, not plan.
    const QList<LayoutSubnetwork>& subnetworks() const { return layout_.subnetworks; }
    const LayoutSubnetwork* subnetwork(int id) const;   // nullptr when there is none
    int subnetworkOf(NodeId node) const;                // its subnetwork's id; 0 when none
    int nextSubnetworkId() const;                       // one more than the largest id
    // The probed output ports, in the order they were added; each port at most once;
    // only nodes the document has. What runners tap and what the file saves.
    const QList<ProbeRef>& probes() const { return probes_; }
    bool hasProbe(NodeId node, const QString& port) const { return probes_.contains(ProbeRef{node, port}); }

    // ---- raw edits (not undoable; for commands and the file loader) -------------
    void applyInsertNode(const NodeRecord& record);     // record.id must be free
    // Its links and probes must be gone; drops its position (no nodeMoved).
    void applyRemoveNode(NodeId id);
    // index -1 (or past the end) appends; otherwise the link lands at links()[index].
    void applyInsertLink(const Link& link, int index = -1);
    void applyRemoveLink(const Link& link);
    void applySetParam(NodeId id, const QString& param, const QVariant& valueOrInvalid);
    void applyRename(NodeId id, const QString& name);
    void applySetBypassed(NodeId id, bool bypassed);
    void applySetRate(double hzOrZero);   // 0: none given (the default applies)
    void applySetSport(const QString& sportOrEmpty);
    // nullopt removes the position. The node must exist when pos is set.
    void applySetPosition(NodeId id, std::optional<QPointF> pos);
    void applyInsertComment(int index, const LayoutComment& comment);   // 0 <= index <= size
    void applySetComment(int index, const LayoutComment& comment);
    void applyRemoveComment(int index);
    // Subnetworks. The caller keeps the invariants of LayoutSubnetwork (checked by
    // Q_ASSERT): insert an unused id (index -1 appends), set or remove an existing one.
    void applyInsertSubnetwork(const LayoutSubnetwork& subnet, int index = -1);
    void applySetSubnetwork(const LayoutSubnetwork& subnet);   // the one with subnet.id
    void applyRemoveSubnetwork(int id);
    // index -1 appends. Returns false (no change) when the port is already probed.
    // The node must exist; the port is not checked (the loader keeps unknown ones).
    bool applyInsertProbe(const ProbeRef& probe, int index = -1);
    void applyRemoveProbe(const ProbeRef& probe);
    // Empties everything (nodes, links, layout, probes, rate) and the undo stack, then
    // emits documentReset(): what follows is another graph (ids are reused), so views
    // and runtimes forget what they showed of this one. The file loader starts here.
    void clear();

signals:
    void nodeAdded(kg::NodeId id);
    void nodeRemoved(kg::NodeId id);
    void nodeRenamed(kg::NodeId id);
    void bypassChanged(kg::NodeId id);
    void linkAdded(const kg::Link& link);
    void linkRemoved(const kg::Link& link);
    void paramChanged(kg::NodeId id, const QString& param);
    void nodeMoved(kg::NodeId id);             // its position was set or removed
    void commentAdded(int index);
    void commentChanged(int index);
    void commentRemoved(int index);
    void subnetworkAdded(int id);
    void subnetworkChanged(int id);            // its name, members or position
    void subnetworkRemoved(int id);
    void layoutChanged();                      // after any position, comment or subnetwork change
    void probeAdded(kg::NodeId node, const QString& port);
    void probeRemoved(kg::NodeId node, const QString& port);
    void rateChanged();                        // rate() changed (changed() follows)
    void sportChanged();                       // sport() changed (changed() follows)
    void documentReset();                      // clear(): the graph is another one now
    void changed();                            // the plan may need recompiling

private:
    bool reaches(NodeId from, NodeId to) const;   // is `to` downstream of `from`?
    // Why `type` cannot take node `id`'s wires ("name.port ..."); empty when it can.
    QString replacementProblem(NodeId id, const NodeTypeInfo& type) const;

    const NodeRegistry& registry_;
    std::map<NodeId, NodeRecord> nodes_;
    QList<Link> links_;
    NodeId nextId_ = 1;
    QString baseDirectory_;
    double rate_ = 0;   // 0: none given
    QString sport_;     // empty: none declared
    EditorLayout layout_;
    QList<ProbeRef> probes_;
    QUndoStack undo_;
    int gestureDepth_ = 0;
    QString gestureText_;
    bool gestureMacroOpen_ = false;   // the outermost gesture's macro, opened at its first edit
};

} // namespace kg

Q_DECLARE_METATYPE(kg::Link)
