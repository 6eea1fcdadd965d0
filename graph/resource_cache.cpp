#include "resource_cache.h"

#include <QDateTime>
#include <QFileInfo>

#include <algorithm>
#include <atomic>

namespace kg {

namespace {

const QLatin1String kMemoryPrefix("memory:");

struct FileStamp {
    QString key;
    std::int64_t modifiedMs = 0;
    std::int64_t size = -1;
};

FileStamp stampOf(const QString& path)
{
    const QFileInfo info(path);
    FileStamp s;
    s.key = info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
    if (info.exists()) {
        s.modifiedMs = info.lastModified().toMSecsSinceEpoch();
        s.size = info.size();
    }
    return s;
}

} // namespace

bool isMemoryResource(const QString& path) { return path.startsWith(kMemoryPrefix); }

ResourceCache& ResourceCache::global()
{
    static ResourceCache cache;
    return cache;
}

std::shared_ptr<const void> ResourceCache::loadErased(const QString& path, std::type_index type, const Made& made,
                                                      QString* error)
{
    const bool memory = isMemoryResource(path);
    const FileStamp stamp = memory ? FileStamp{path, 0, -1} : stampOf(path);
    {
        std::lock_guard lock(mutex_);
        for (Entry& e : entries_) {
            if (e.key != stamp.key || e.type != type)
                continue;
            if (e.memory || (e.modifiedMs == stamp.modifiedMs && e.size == stamp.size)) {
                e.lastUse = ++clock_;
                ++hits_;
                return e.value;
            }
        }
        if (memory) {
            if (error)
                *error = QStringLiteral("%1: no such in-memory resource").arg(path);
            return nullptr;
        }
        ++misses_;
    }
    std::shared_ptr<const void> value = made(path, error);
    if (!value)
        return nullptr;
    std::lock_guard lock(mutex_);
    auto same = [&](const Entry& e) { return e.key == stamp.key && e.type == type; };
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), same), entries_.end());
    Entry e;
    e.key = stamp.key;
    e.type = type;
    e.modifiedMs = stamp.modifiedMs;
    e.size = stamp.size;
    e.value = value;
    e.lastUse = ++clock_;
    entries_.push_back(std::move(e));
    evictLocked();
    return value;
}

bool ResourceCache::putErased(const QString& name, std::type_index type, std::shared_ptr<const void> value)
{
    if (!isMemoryResource(name) || !value)
        return false;
    std::lock_guard lock(mutex_);
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == name; }),
                   entries_.end());
    Entry e;
    e.key = name;
    e.type = type;
    e.value = std::move(value);
    e.lastUse = ++clock_;
    e.memory = true;
    entries_.push_back(std::move(e));
    return true;
}

void ResourceCache::remove(const QString& name)
{
    std::lock_guard lock(mutex_);
    const QString key = isMemoryResource(name) ? name : stampOf(name).key;
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; }),
                   entries_.end());
}

void ResourceCache::clear()
{
    std::lock_guard lock(mutex_);
    entries_.clear();
}

void ResourceCache::setCapacity(std::size_t files)
{
    std::lock_guard lock(mutex_);
    capacity_ = files;
    evictLocked();
}

std::uint64_t ResourceCache::hits() const
{
    std::lock_guard lock(mutex_);
    return hits_;
}

std::uint64_t ResourceCache::misses() const
{
    std::lock_guard lock(mutex_);
    return misses_;
}

QString ScopedMemoryResource::freshName(const QString& prefix)
{
    static std::atomic<std::uint64_t> next{0};
    return QStringLiteral("memory:%1-%2").arg(prefix).arg(next.fetch_add(1) + 1);
}

void ResourceCache::evictLocked()
{
    for (;;) {
        std::size_t files = 0;
        auto oldest = entries_.end();
        for (auto it = entries_.begin(); it != entries_.end(); ++it) {
            if (it->memory)
                continue;
            ++files;
            if (oldest == entries_.end() || it->lastUse < oldest->lastUse)
                oldest = it;
        }
        if (files <= capacity_ || oldest == entries_.end())
            return;
        entries_.erase(oldest);
    }
}

} // namespace kg
