// The GUI side of a pose channel: the channel's one reader (its triple buffer has a
// single consumer), shared by every viewer of that channel, so several viewports on
// one channel all see each frame. poll() takes the newest ViewFrame if one arrived;
// any viewer may call it each display frame (the first call per frame does the copy).
// Thread: GUI thread only.
#pragma once

#include "nodes/body/pose_channel.h"

#include <QString>

#include <cstdint>
#include <memory>

namespace kg::ui {

class ChannelReader {
public:
    // The reader of channel `name`, made on first use and kept while anyone holds it.
    static std::shared_ptr<ChannelReader> forChannel(const QString& name);

    explicit ChannelReader(const QString& name);
    const QString& name() const { return name_; }
    // Takes the newest frame if one arrived; true when it did.
    bool poll();
    const nodes::ViewFrame& latest() const { return latest_; }
    // Forgets the channel's last frame (another graph was opened): a frame the channel
    // holds unread is dropped and latest() is an empty frame (nothing to draw) until
    // the next one arrives. Call it while nothing writes the channel (the run stopped).
    void forget();
    // Frames taken since the reader was made (viewers compare it to know they are behind).
    std::uint64_t sequence() const { return sequence_; }

private:
    QString name_;
    std::shared_ptr<nodes::PoseChannel> channel_;
    nodes::ViewFrame latest_;
    std::uint64_t sequence_ = 0;
};

} // namespace kg::ui
