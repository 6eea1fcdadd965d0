// The process's live devices, shared by the nodes that name them: two source.tracker
// nodes (or the old and the new plan of one edit) with the same source URI use one
// TrackerDevice, started when the first acquires it and stopped when the last lets go.
//
// Thread: acquire() from a node's configure(), on the compiling thread (graph/node.h:
// the editor's compile worker, the CLI's main thread), any thread but the scheduler's;
// the returned shared_ptr may be released on any thread but the scheduler's (the
// destructor joins the device thread). A mutex guards the table.
#pragma once

#include "device_uri.h"
#include "tracker_device.h"

#include <map>
#include <memory>
#include <mutex>

namespace kg::devices {

class DeviceHub {
public:
    static DeviceHub& global();

    // The device for a live URI (fastrak, liberty, patriot), started; never nullptr
    // for a live URI (a device that is not there yet keeps trying to open, and says so
    // in its status).
    std::shared_ptr<TrackerDevice> acquire(const DeviceUri& uri);

private:
    std::mutex mutex_;
    std::map<QString, std::weak_ptr<TrackerDevice>> devices_;
};

} // namespace kg::devices
