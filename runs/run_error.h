// The one error the runners of runs/ throw: a message that names where (the graph
// file, the node, the JSON path, the device, the option) and whether it is the
// caller's request that is wrong (Usage: a bad option value, a missing estimator)
// or the run that failed (Failed: a file that cannot be read or written, a graph
// that does not compile, a device that does not answer). Callers map it to what they
// show: kinegraph-cli prints the message and exits 2 for Usage, 1 for Failed; the
// editor shows it. Thread: any.
#pragma once

#include <QString>

namespace kg::runs {

struct RunError {
    enum Kind { Failed, Usage };
    QString message;
    Kind kind = Failed;
};

} // namespace kg::runs
