// GraphDocument's subnetwork queries and raw edits (graph_document.h). Kept apart
// from graph_document.cpp: subnetworks are editor layout, and nothing here emits
// changed(), so grouping never recompiles the plan.
#include "graph_document.h"

#include <algorithm>

namespace kg {

namespace {

int indexOf(const QList<LayoutSubnetwork>& list, int id)
{
    for (int i = 0; i < list.size(); ++i)
        if (list[i].id == id)
            return i;
    return -1;
}

} // namespace

const LayoutSubnetwork* GraphDocument::subnetwork(int id) const
{
    const int i = indexOf(layout_.subnetworks, id);
    return i < 0 ? nullptr : &layout_.subnetworks[i];
}

int GraphDocument::subnetworkOf(NodeId node) const
{
    for (const LayoutSubnetwork& s : layout_.subnetworks)
        if (std::binary_search(s.members.begin(), s.members.end(), node))
            return s.id;
    return 0;
}

int GraphDocument::nextSubnetworkId() const
{
    int id = 0;
    for (const LayoutSubnetwork& s : layout_.subnetworks)
        id = std::max(id, s.id);
    return id + 1;
}

void GraphDocument::applyInsertSubnetwork(const LayoutSubnetwork& subnet, int index)
{
    Q_ASSERT(subnet.id > 0 && !subnetwork(subnet.id) && !subnet.members.isEmpty());
    Q_ASSERT(std::is_sorted(subnet.members.begin(), subnet.members.end()));
    Q_ASSERT(std::none_of(subnet.members.begin(), subnet.members.end(), [this](NodeId n) { return subnetworkOf(n) != 0; }));
    if (index < 0 || index > layout_.subnetworks.size())
        index = int(layout_.subnetworks.size());
    layout_.subnetworks.insert(index, subnet);
    emit subnetworkAdded(subnet.id);
    emit layoutChanged();
}

void GraphDocument::applySetSubnetwork(const LayoutSubnetwork& subnet)
{
    const int i = indexOf(layout_.subnetworks, subnet.id);
    Q_ASSERT(i >= 0 && !subnet.members.isEmpty());
    if (i < 0 || layout_.subnetworks[i] == subnet)
        return;
    layout_.subnetworks[i] = subnet;
    emit subnetworkChanged(subnet.id);
    emit layoutChanged();
}

void GraphDocument::applyRemoveSubnetwork(int id)
{
    const int i = indexOf(layout_.subnetworks, id);
    if (i < 0)
        return;
    layout_.subnetworks.removeAt(i);
    emit subnetworkRemoved(id);
    emit layoutChanged();
}

} // namespace kg
