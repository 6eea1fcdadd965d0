#include "channel_reader.h"

#include <QHash>

namespace kg::ui {

std::shared_ptr<ChannelReader> ChannelReader::forChannel(const QString& name)
{
    static QHash<QString, std::weak_ptr<ChannelReader>> readers;   // GUI thread only
    std::shared_ptr<ChannelReader> r = readers.value(name).lock();
    if (!r) {
        r = std::make_shared<ChannelReader>(name);
        readers.insert(name, r);
    }
    return r;
}

ChannelReader::ChannelReader(const QString& name) : name_(name), channel_(nodes::poseChannel(name)) {}

bool ChannelReader::poll()
{
    if (!channel_->readLatest(&latest_))
        return false;
    ++sequence_;
    return true;
}

void ChannelReader::forget()
{
    channel_->readLatest(&latest_);
    latest_ = nodes::ViewFrame{};
    ++sequence_;
}

} // namespace kg::ui
