// Turns a graph (a GraphSnapshot of the document and its probes) into an immutable
// Plan, through the steps in compile_steps.h.
//
// Edits cost what they change: the compiler remembers the instances of its last
// successful compile, and a node whose id, type, parameter values, rate and folder
// are unchanged moves into the new plan as the same instance, state and all, without
// configure() or prepare(). A parameter edit configures one node; a wire edit none.
// (Instances are remembered weakly: only while a plan still owns them.)
//
// Thread: one thread at a time per Compiler, any thread (GraphRuntime compiles on
// its worker thread). The document overloads take a snapshot first and must be
// called on the document's thread. Refuses an invalid graph with every reason found,
// each naming the node and port. compileIfChanged() compares the snapshot field by
// field with the last successful compile's and skips the work when nothing changed.
// Two plans from one Compiler may share node instances: run only one of them at a
// time (as a Scheduler does); a fresh Compiler shares nothing.
#pragma once

#include "compile_steps.h"
#include "plan.h"

#include <QList>

#include <optional>

namespace kg {

class GraphDocument;

struct CompileResult {
    std::unique_ptr<Plan> plan;      // null on error or when unchanged
    QList<CompileError> errors;
    bool unchanged = false;          // compileIfChanged found nothing new
    std::size_t configured = 0;      // instances made and configured by this compile
    std::size_t reused = 0;          // instances taken over from the previous compile
    bool ok() const { return errors.isEmpty(); }
    QString errorText() const;       // one line per error
};

class Compiler {
public:
    CompileResult compile(const GraphSnapshot& snapshot);
    CompileResult compileIfChanged(const GraphSnapshot& snapshot);
    CompileResult compile(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare);
    CompileResult compileIfChanged(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare);
    // Forget the last compile: the next compileIfChanged() compiles, and configures
    // every node afresh (e.g. to re-read files that changed on disk).
    void invalidate();

private:
    std::optional<GraphSnapshot> last_;
    compile::InstanceCache instances_;
};

} // namespace kg
