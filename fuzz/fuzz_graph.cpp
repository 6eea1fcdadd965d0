#include "fuzz_target.h"

#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static kg::NodeRegistry* registry = [] {
        auto* r = new kg::NodeRegistry;   // lives for the process
        kg::nodes::registerBuiltinNodes(*r);
        return r;
    }();
    kg::GraphDocument doc(*registry);
    const kg::GraphLoadResult r = kg::loadGraphFromJson(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)),
                                                        kg::fuzz::kFileName, doc);
    if (!r.ok) {
        if (r.errors.isEmpty())
            kg::fuzz::broken("a graph was refused without an error", {});
        for (const auto& e : r.errors) {
            if (e.file != kg::fuzz::kFileName)
                kg::fuzz::broken("a graph error does not name the file", e.file);
            if (e.message.contains(QLatin1Char('\n')) || e.message.size() > 600)
                kg::fuzz::broken("a graph error is not one short line", e.message);
        }
    } else if (kg::loadGraphFromJson(kg::graphToJson(doc), kg::fuzz::kFileName, doc).ok == false) {
        kg::fuzz::broken("a graph that loaded does not load again after saving", {});
    }
    return 0;
}
