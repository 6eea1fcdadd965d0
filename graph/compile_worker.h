// Compiles graph snapshots on a thread of its own, so an edit in the editor never
// waits for a compile (configure() may read files, fit nothing on the GUI thread).
//
// Only the latest request matters: a request not yet started is replaced by a newer
// one. Each request carries the caller's generation number; `done` gets it back with
// the result, and the caller drops results older than its latest edit.
//
// Threads: request(), compileNow(), invalidate() and the destructor on the control
// thread; `done` runs on the worker thread (GraphRuntime re-posts it to its own
// thread). One Compiler serves both paths under a mutex, so instance reuse sees
// every compile. The destructor waits for a compile in progress and drops a pending
// request (its `done` is not called).
#pragma once

#include "compiler.h"

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace kg {

class CompileWorker {
public:
    using Done = std::function<void(std::uint64_t generation, CompileResult result)>;

    explicit CompileWorker(Done done);
    ~CompileWorker();
    CompileWorker(const CompileWorker&) = delete;
    CompileWorker& operator=(const CompileWorker&) = delete;

    void request(std::uint64_t generation, GraphSnapshot snapshot);
    // Compiles on the calling thread (after a compile in progress, if any).
    CompileResult compileNow(const GraphSnapshot& snapshot);
    // The next compile configures every node afresh.
    void invalidate();

private:
    struct Job {
        std::uint64_t generation = 0;
        GraphSnapshot snapshot;
    };
    void threadMain();

    Done done_;
    mutable std::mutex jobMutex_;
    std::condition_variable wake_;
    std::optional<Job> job_;
    bool stop_ = false;
    std::mutex compilerMutex_;
    Compiler compiler_;
    std::thread thread_;   // last: starts after every member above exists
};

} // namespace kg
