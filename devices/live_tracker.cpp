#include "live_tracker.h"

#include "polhemus_tracker.h"

#include <list>
#include <mutex>

namespace kg::devices {
namespace {

struct Registry {
    std::mutex mutex;
    std::list<TrackerVendor> vendors;   // a list: pointers handed out stay valid
    bool builtins = false;
};

Registry& registry()
{
    static Registry r;
    return r;
}

bool addLocked(Registry& r, TrackerVendor vendor)
{
    for (const TrackerVendor& v : r.vendors)
        for (const QString& s : vendor.schemes)
            if (v.schemes.contains(s))
                return false;
    r.vendors.push_back(std::move(vendor));
    return true;
}

void addBuiltinsLocked(Registry& r)
{
    if (r.builtins)
        return;
    r.builtins = true;
    addLocked(r, polhemusVendor());
}

} // namespace

bool registerTrackerVendor(TrackerVendor vendor)
{
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    addBuiltinsLocked(r);
    return addLocked(r, std::move(vendor));
}

const TrackerVendor* trackerVendorFor(const QString& uri)
{
    const qsizetype colon = uri.indexOf(QLatin1Char(':'));
    if (colon <= 0)
        return nullptr;
    const QString scheme = uri.left(colon).toLower();
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    addBuiltinsLocked(r);
    for (const TrackerVendor& v : r.vendors)
        if (v.schemes.contains(scheme))
            return &v;
    return nullptr;
}

} // namespace kg::devices
