// The base of the live OSC output nodes (io.vmc_out, io.vrchat_trackers): the
// stream's parameters (enabled, host, port, max_rate, bundle, max_datagram), its
// lifetime (made and started in prepare, kept across a recompile that changes
// nothing it depends on, drained by finishOutput), the per-frame send with its rate
// gate and problem text, and the LiveOutput status. A node derives from it with its
// Frame, says how to encode one (encoder(), on the sender thread) and how to fill
// one from its inputs (send(), on the scheduler thread).
// Threads: as osc_stream.h.
#pragma once

#include "live_io_nodes.h"
#include "osc_stream.h"

#include "graph/node_spec.h"

namespace kg::nodes {

struct OscOutputState {
    RateGate gate;
    std::int64_t sent = 0;
};

template <typename N, typename Frame>
class OscOutputNode : public SpecNode<N, OscOutputState>, public LiveOutput {
public:
    void prepare(const PrepareContext&) override
    {
        if (!enabled_)
            return;
        stream_ = std::make_shared<OscStream<Frame>>(options_, encoder());
        QString why;
        if (!stream_->start(&why))
            stream_.reset();   // reported by send()
    }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<OscOutputNode&>(previous);
        if (stream_ && o.stream_ && o.key_ == key_)
            std::swap(stream_, o.stream_);   // ours (never fed) goes with the old plan
        SpecNode<N, OscOutputState>::adoptState(previous);
    }
    // After a batch run: the queued frames go out before the plan (and the sender) goes.
    bool finishOutput(QString*) override
    {
        if (stream_)
            stream_->waitSent(2.0);
        return true;
    }

    // LiveOutput
    bool isStreaming() const override { return stream_ != nullptr; }
    QString streamStatus() const override
    {
        if (!stream_)
            return {};
        const net::OscSenderStats s = stream_->stats();
        return QStringLiteral("%1 udp %2:%3: %4 frames, %5 datagrams (largest %6 bytes), %7 refused, %8 unreachable, %9 dropped")
            .arg(this->typeLabel(), options_.host)
            .arg(options_.port)
            .arg(s.frames)
            .arg(s.datagrams)
            .arg(s.largestDatagram)
            .arg(s.refused)
            .arg(s.unreachable)
            .arg(stream_->dropped());
    }

protected:
    // Compiling thread (prepare): the function the sender thread encodes frames with.
    virtual typename OscStream<Frame>::EncodeFrame encoder() const = 0;
    virtual QString typeLabel() const = 0;

    // Scheduler thread: one frame through the rate gate into the queue (`fill`
    // writes it in place), the problem text, and the frames / dropped outputs.
    template <typename Fill>
    void send(const FrameContext& f, const PortIO& io, int framesOut, int droppedOut, Fill&& fill)
    {
        if (!enabled_) {
            this->clearProblem();
        } else if (!stream_) {
            this->reportProblem("cannot open the UDP socket to host:port (see the log)");
        } else {
            if (this->state_.gate.pass(f.time, maxRate_) && stream_->push(fill, !f.realTime))
                ++this->state_.sent;
            if (const char* p = stream_->problem(net::steadyNow()))
                this->reportProblem(p);
            else
                this->clearProblem();
        }
        io.output<Scalar>(framesOut) = double(this->state_.sent);
        io.output<Scalar>(droppedOut) = stream_ ? double(stream_->dropped()) : 0.0;
    }

    // Compiling thread, from configured(): checks the stream's parameters, resolves
    // the host (a bad one fails the compile, naming it) and records what the running
    // sender depends on (`more`: the node's own parameters that its encoder reads).
    bool configureStream(const QString& more, QString* error)
    {
        options_.host = host_.trimmed();
        options_.port = port_;
        options_.bundles = bundle_;
        options_.maxDatagram = std::size_t(maxDatagram_);
        if (enabled_) {
            net::UdpSender probe;
            QString why;
            if (!probe.open(options_.host, options_.port, &why)) {
                *error = QStringLiteral("host: %1").arg(why);
                return false;
            }
        }
        key_ = QStringLiteral("%1|%2|%3|%4|%5").arg(options_.host).arg(port_).arg(bundle_).arg(maxDatagram_).arg(more).toStdString();
        return true;
    }

    // The stream's parameters, for the node's spec().
    static NodeSpec<N>& streamParams(NodeSpec<N>& s, int defaultPort, const QString& hostText, const QString& portText)
    {
        return s.boolean("enabled", &N::enabled_, true, "Send; off sends nothing (no socket, no thread).")
            .string("host", &N::host_, QStringLiteral("127.0.0.1"), hostText)
            .integer("port", &N::port_, defaultPort, {1, 65535}, "", portText)
            .scalar("max_rate", &N::maxRate_, 60.0, {1.0, 1000.0}, "Hz",
                    "At most this many frames a second (by the graph's clock): VSeeFace and others choke above ~200 Hz.")
            .boolean("bundle", &N::bundle_, true, "One OSC bundle per frame (split below max_datagram); off: plain messages.")
            .integer("max_datagram", &N::maxDatagram_, 1400, {64, 65507}, "bytes",
                     "Largest datagram: a frame is cut into several bundles below this (1400 fits a 1500-byte MTU).");
    }

    bool enabled_ = true;
    QString host_;
    int port_ = 0;
    double maxRate_ = 60;
    bool bundle_ = true;
    int maxDatagram_ = 1400;

private:
    net::OscSenderOptions options_;
    std::string key_;   // what the running sender depends on; adoptState compares it
    std::shared_ptr<OscStream<Frame>> stream_;
};

} // namespace kg::nodes
