// Read-only resources that nodes load when they are configured (take files,
// regression sets, body files), cached and shared between node instances and plans,
// so an edit that re-configures a node does not read its file again.
//
// A file resource is keyed by its canonical path and checked against the file's
// modification time and size at every lookup: a file changed on disk is read again.
// A memory resource (a name starting with "memory:", see isMemoryResource) is put in
// by a runner (eval and fit hand a take or a body to the graph this way, without a
// temporary file) and stays until removed; a graph's file parameter names it.
//
// Values are immutable once loaded (shared_ptr<const T>): any number of nodes and
// threads may read them. Thread: every method may be called from any thread except
// the scheduler's (a mutex guards the table; a loader runs outside it, so two
// threads missing the same file at once may both read it, and the first one stored
// wins). Capacity: the most recently used file resources are kept (16 by default);
// memory resources are never evicted.
#pragma once

#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <typeindex>
#include <vector>

namespace kg {

// True for "memory:NAME": a resource a runner put in, never a path on disk. The
// compiler does not resolve such a file parameter against the graph's folder.
bool isMemoryResource(const QString& path);

class ResourceCache {
public:
    template <typename T>
    using Loader = std::function<bool(const QString& path, T* out, QString* error)>;

    // The process-wide cache the built-in nodes use.
    static ResourceCache& global();

    // The resource at `path`: from the cache when the file has not changed since it
    // was loaded, else read with `loader` (which names the file in *error on failure).
    // A memory name that was never put fails with an error naming it.
    template <typename T>
    std::shared_ptr<const T> load(const QString& path, const Loader<T>& loader, QString* error)
    {
        auto made = [&loader](const QString& p, QString* why) -> std::shared_ptr<const void> {
            auto value = std::make_shared<T>();
            if (!loader(p, value.get(), why))
                return nullptr;
            return value;
        };
        return std::static_pointer_cast<const T>(loadErased(path, std::type_index(typeid(T)), made, error));
    }

    // Puts (or replaces) the memory resource `name` ("memory:..."); returns false for
    // a name without that prefix.
    template <typename T>
    bool put(const QString& name, std::shared_ptr<const T> value)
    {
        return putErased(name, std::type_index(typeid(T)), std::move(value));
    }
    void remove(const QString& name);
    void clear();
    void setCapacity(std::size_t files);

    std::uint64_t hits() const;
    std::uint64_t misses() const;   // loads that read a file

private:
    using Made = std::function<std::shared_ptr<const void>(const QString&, QString*)>;
    struct Entry {
        QString key;                     // canonical path, or the memory name
        std::type_index type = std::type_index(typeid(void));
        std::int64_t modifiedMs = 0;
        std::int64_t size = -1;
        std::shared_ptr<const void> value;
        std::uint64_t lastUse = 0;
        bool memory = false;
    };

    std::shared_ptr<const void> loadErased(const QString& path, std::type_index type, const Made& made, QString* error);
    bool putErased(const QString& name, std::type_index type, std::shared_ptr<const void> value);
    void evictLocked();

    mutable std::mutex mutex_;
    std::vector<Entry> entries_;
    std::size_t capacity_ = 16;
    std::uint64_t clock_ = 0;
    std::uint64_t hits_ = 0;
    std::uint64_t misses_ = 0;
};

// A memory resource for the life of this object: put under a fresh name
// ("memory:PREFIX-N", unique in the process) on construction, removed on
// destruction. Nodes that loaded it keep their shared_ptr. Thread: as ResourceCache.
class ScopedMemoryResource {
public:
    template <typename T>
    ScopedMemoryResource(const QString& prefix, std::shared_ptr<const T> value, ResourceCache& cache = ResourceCache::global())
        : cache_(cache), name_(freshName(prefix))
    {
        cache_.put<T>(name_, std::move(value));
    }
    ~ScopedMemoryResource() { cache_.remove(name_); }
    ScopedMemoryResource(const ScopedMemoryResource&) = delete;
    ScopedMemoryResource& operator=(const ScopedMemoryResource&) = delete;
    const QString& name() const { return name_; }

private:
    static QString freshName(const QString& prefix);
    ResourceCache& cache_;
    QString name_;
};

} // namespace kg
