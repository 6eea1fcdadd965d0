#include "compile_worker.h"

namespace kg {

CompileWorker::CompileWorker(Done done) : done_(std::move(done)), thread_(&CompileWorker::threadMain, this) {}

CompileWorker::~CompileWorker()
{
    {
        std::lock_guard lock(jobMutex_);
        stop_ = true;
        job_.reset();
    }
    wake_.notify_all();
    thread_.join();
}

void CompileWorker::request(std::uint64_t generation, GraphSnapshot snapshot)
{
    {
        std::lock_guard lock(jobMutex_);
        job_ = Job{generation, std::move(snapshot)};
    }
    wake_.notify_one();
}

CompileResult CompileWorker::compileNow(const GraphSnapshot& snapshot)
{
    std::lock_guard lock(compilerMutex_);
    return compiler_.compile(snapshot);
}

void CompileWorker::invalidate()
{
    std::lock_guard lock(compilerMutex_);
    compiler_.invalidate();
}

void CompileWorker::threadMain()
{
    for (;;) {
        Job job;
        {
            std::unique_lock lock(jobMutex_);
            wake_.wait(lock, [this] { return stop_ || job_.has_value(); });
            if (stop_)
                return;
            job = std::move(*job_);
            job_.reset();
        }
        CompileResult result;
        {
            std::lock_guard lock(compilerMutex_);
            result = compiler_.compile(job.snapshot);
        }
        done_(job.generation, std::move(result));
    }
}

} // namespace kg
