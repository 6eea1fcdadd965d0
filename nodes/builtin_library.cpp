#include "builtin_library.h"

#include "basic/basic_nodes.h"
#include "body/body_nodes.h"
#include "io/recording_nodes.h"
#include "graph/node_registry.h"
#include "io/live_io_nodes.h"

namespace kg::nodes {

void BuiltinNodeLibrary::registerNodes(NodeRegistry& registry)
{
    for (auto family : {nodes::constantNodeTypes, nodes::clockNodeTypes, nodes::oscillatorNodeTypes,
                        nodes::scalarMathNodeTypes, nodes::vec3NodeTypes, nodes::transformNodeTypes,
                        nodes::transformChannelNodeTypes})
        for (NodeTypeInfo& t : family())
            registry.add(std::move(t));
    for (auto make : {nodes::performerNodeType, nodes::segmentNodeType, nodes::toolGripNodeType, nodes::footLockNodeType,
                      nodes::twoBoneIkNodeType, nodes::swivelMeasureNodeType, nodes::yawStateNodeType,
                      nodes::regressionSwivelNodeType, nodes::poseAssemblerNodeType, nodes::skeletonRenderNodeType,
                      nodes::truthPoseNodeType, nodes::bvhWriterNodeType, nodes::regressionInputsNodeType,
                      nodes::poleSwivelNodeType, nodes::learnedSwivelNodeType,
                      nodes::takeSourceNodeType, nodes::trackerSourceNodeType, nodes::trackerSplitNodeType, nodes::swingPhaseNodeType,
                      nodes::takeRecorderNodeType, nodes::vmcOutNodeType, nodes::vrchatTrackersNodeType,
                      nodes::vmcInNodeType})
        registry.add(make());
}

void registerBuiltinNodes(NodeRegistry& registry)
{
    static BuiltinNodeLibrary library;
    registry.addLibrary(library, nullptr, NodeLibraryInfo{QString(), QStringLiteral(KINEGRAPH_VERSION), QString()});
}

} // namespace kg::nodes
