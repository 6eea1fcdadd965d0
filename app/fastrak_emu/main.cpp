// kinegraph-fastrak-emu: a FASTRAK on a pseudo-terminal, for tests and for trying a
// live graph without the hardware.
//
// Opens a pty, makes a stable symbolic link to it (--link, default
// /tmp/kinegraph-fastrak-PID) and prints the link's path as the first line on stdout;
// answers the driver's commands (devices/polhemus/fastrak_device_model.h) and, in
// continuous mode, streams the records of the active stations in turn at the
// FASTRAK's 120 Hz system rate (times --speed), in the format the driver configured,
// from a take (--take) or a mocap file (--mocap, through the virtual capture).
// Station 1 is the shoulder tracker, 2 the waist, 3 the tool, 4 --station4 ROLE.
// The transmitter sits where source.tracker assumes by default (2 m above the origin,
// level; --transmitter-height).
//
// Faults (--faults garbage,truncate,station,stall,disconnect), one at a time at random
// device times (mean --fault-every seconds, --seed), each followed by a good record:
//   garbage     1..32 bytes of line noise between records (never '0' or '2', the
//               bytes that start records, so the fault run's accounting is exact)
//   truncate    a record cut short, the next record right after it
//   station     a whole record with a station that is not active
//   stall       no output for --stall-seconds (real time)
//   disconnect  waits until the driver has read everything, closes the pty (the
//               driver's port reports an error), opens a new one behind the same link
//               after --disconnect-seconds, and powers on again (configuration lost)
// Device time 0 plays take time --start. Ends after --records N records, or
// --duration S seconds of device time, or at the end of the take (unless --loop), or on SIGINT/SIGTERM; then prints one JSON line of
// what it sent: {"sent": records of any kind, "good", "truncated", "station",
// "garbage_bytes", "stalls", "disconnects", "commands", "unknown_commands"}.
#include "capture/mocap_take.h"
#include "devices/polhemus/fastrak_device_model.h"
#include "devices/polhemus/fastrak_protocol.h"
#include "devices/polhemus/polhemus_frame.h"
#include "take/take.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

namespace {

using namespace kg;
using namespace kg::devices::polhemus;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

[[noreturn]] void die(const QString& message)
{
    std::fprintf(stderr, "kinegraph-fastrak-emu: %s\n", qPrintable(message));
    std::exit(1);
}

struct Pty {
    int master = -1;
    int slave = -1;   // kept open so the master never reads EIO between clients
    std::string path;

    bool open(QString* error)
    {
        master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
            *error = QStringLiteral("cannot open a pseudo-terminal: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
            return false;
        }
        path = ptsname(master);
        slave = ::open(path.c_str(), O_RDWR | O_NOCTTY);
        if (slave < 0) {
            *error = QStringLiteral("%1: %2").arg(QString::fromStdString(path), QString::fromLocal8Bit(std::strerror(errno)));
            return false;
        }
        termios t{};
        tcgetattr(slave, &t);
        cfmakeraw(&t);
        tcsetattr(slave, TCSANOW, &t);
        return true;
    }
    void close()
    {
        if (master >= 0)
            ::close(master);
        if (slave >= 0)
            ::close(slave);
        master = slave = -1;
    }
    // Bytes written that no client has read yet.
    int unread() const
    {
        int n = 0;
        return ioctl(slave, FIONREAD, &n) == 0 ? n : 0;
    }
    // Waits (up to `seconds`) until the client has read everything written: the
    // slave's input queue empty three times 5 ms apart (bytes can be in the pty's
    // flip buffer, not yet counted, for a moment after a write).
    void drain(double seconds) const
    {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        int empty = 0;
        while (empty < 3 && std::chrono::steady_clock::now() < until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            empty = unread() == 0 ? empty + 1 : 0;
        }
    }
    bool write(const std::uint8_t* data, std::size_t size)
    {
        while (size > 0) {
            const ssize_t n = ::write(master, data, size);
            if (n < 0) {
                if (errno == EAGAIN) {
                    pollfd p{master, POLLOUT, 0};
                    ::poll(&p, 1, 50);
                    if (g_stop)
                        return false;
                    continue;
                }
                return false;
            }
            data += n;
            size -= std::size_t(n);
        }
        return true;
    }
};

void pointLink(const std::string& link, const std::string& target)
{
    const std::string temp = link + ".new";
    ::unlink(temp.c_str());
    if (::symlink(target.c_str(), temp.c_str()) != 0 || ::rename(temp.c_str(), link.c_str()) != 0)
        die(QStringLiteral("%1: cannot make the link: %2").arg(QString::fromStdString(link), QString::fromLocal8Bit(std::strerror(errno))));
}

enum Fault { Garbage, Truncate, Station, Stall, Disconnect, FaultKinds };
const char* const kFaultNames[FaultKinds] = {"garbage", "truncate", "station", "stall", "disconnect"};

// What the command line asks for (the header above), checked.
struct EmuOptions {
    take::Take take;
    double speed = 1, faultEvery = 5, stallSeconds = 0.5, disconnectSeconds = 0.3, height = 2, startAt = 0;
    std::uint64_t maxRecords = 0;   // 0: no limit
    double maxDuration = 0;         // device seconds; 0: no limit
    bool loop = false;
    std::uint64_t seed = 1;
    std::vector<Fault> faults;
    std::array<int, 4> column{};    // station - 1 -> the take's tracker column, -1: no receiver
    unsigned plugged = 0;           // stations with a receiver
    std::string link;
    QString stampsPath;             // empty: no --stamps
};

void addEmuOptions(QCommandLineParser& p)
{
    p.setApplicationDescription("A Polhemus FASTRAK on a pseudo-terminal, streaming a take or a mocap file.");
    p.addHelpOption();
    p.addOption({"take", "Take CSV to stream (its shoulder, waist, tool trackers).", "FILE.csv"});
    p.addOption({"mocap", "Mocap file (.bvh, or .amc with its .asf beside) to stream through the virtual capture.", "FILE"});
    p.addOption({"speed", "Run this many times faster than real time (default 1).", "X", "1"});
    p.addOption({"loop", "Start the take again at its end."});
    p.addOption({"start", "Take time that device time 0 plays, s (default 0).", "S", "0"});
    p.addOption({"records", "Stop after this many records.", "N"});
    p.addOption({"duration", "Stop after this many seconds of device time.", "S"});
    p.addOption({"faults", "Comma list of garbage, truncate, station, stall, disconnect.", "LIST"});
    p.addOption({"fault-every", "Mean device seconds between faults (default 5).", "S", "5"});
    p.addOption({"seed", "Seed of the fault times and kinds (default 1).", "N", "1"});
    p.addOption({"stall-seconds", "Length of a stall, real time (default 0.5).", "S", "0.5"});
    p.addOption({"disconnect-seconds", "Time unplugged, real time (default 0.3).", "S", "0.3"});
    p.addOption({"link", "Path of the stable link to the pty (default /tmp/kinegraph-fastrak-PID).", "PATH"});
    p.addOption({"station4", "Take tracker on station 4 (e.g. left_ankle); default: no receiver there.", "ROLE"});
    p.addOption({"transmitter-height", "Transmitter height above the floor, m (default 2).", "M", "2"});
    p.addOption({"stamps", "Write the steady-clock time (s) each cycle's last record was written, a line each, at exit "
                           "(kinegraph-bench-live's device-to-wire latency).", "FILE"});
}

EmuOptions emuOptionsFrom(const QCommandLineParser& p)
{
    EmuOptions o;
    if (p.isSet("take") == p.isSet("mocap"))
        die(QStringLiteral("give one of --take FILE.csv or --mocap FILE"));
    QString error;
    if (p.isSet("take") ? !take::loadTake(p.value("take"), &o.take, &error) : !capture::loadMocapTake(p.value("mocap"), &o.take, &error))
        die(error);
    if (o.take.frameCount() == 0)
        die(QStringLiteral("%1: the take has no frames").arg(p.value(p.isSet("take") ? "take" : "mocap")));
    auto number = [&](const char* name, double lo, double hi) {
        bool ok = false;
        const double v = p.value(name).toDouble(&ok);
        if (!ok || !(v >= lo && v <= hi))
            die(QStringLiteral("--%1 '%2' is not a number from %3 to %4").arg(name, p.value(name)).arg(lo).arg(hi));
        return v;
    };
    o.speed = number("speed", 0.01, 1000);
    o.faultEvery = number("fault-every", 0.01, 1e6);
    o.stallSeconds = number("stall-seconds", 0, 60);
    o.disconnectSeconds = number("disconnect-seconds", 0, 60);
    o.height = number("transmitter-height", -100, 100);
    o.maxRecords = p.isSet("records") ? std::uint64_t(number("records", 1, 1e12)) : 0;
    o.maxDuration = p.isSet("duration") ? number("duration", 0.001, 1e7) : 0;
    o.loop = p.isSet("loop");
    o.startAt = number("start", 0, 1e7);
    o.seed = std::uint64_t(number("seed", 0, 1e18));
    if (p.isSet("faults"))
        for (const QString& f : p.value("faults").split(',', Qt::SkipEmptyParts)) {
            int k = 0;
            while (k < FaultKinds && f != QLatin1String(kFaultNames[k]))
                ++k;
            if (k == FaultKinds)
                die(QStringLiteral("--faults: unknown fault '%1' (garbage, truncate, station, stall, disconnect)").arg(f));
            o.faults.push_back(Fault(k));
        }
    const take::Take& take = o.take;
    o.column = {take.trackerIndex("shoulder"), take.trackerIndex("waist"), take.trackerIndex("tool"),
                p.isSet("station4") ? take.trackerIndex(p.value("station4")) : -1};
    if (p.isSet("station4") && o.column[3] < 0)
        die(QStringLiteral("--station4 %1: the take has no such tracker (it has %2)").arg(p.value("station4"), take.trackers.join(", ")));
    for (int s = 0; s < 4; ++s)
        if (o.column[size_t(s)] >= 0)
            o.plugged |= 1u << s;
    if (!o.plugged)
        die(QStringLiteral("the take has none of shoulder, waist, tool"));
    o.link = p.isSet("link") ? p.value("link").toStdString() : "/tmp/kinegraph-fastrak-" + std::to_string(::getpid());
    o.stampsPath = p.value("stamps");
    return o;
}

// The device: answers the host's commands and streams the records of the active
// stations, one per 120 Hz slot (times --speed), with the faults asked for.
class Emulator {
public:
    explicit Emulator(EmuOptions options)
        : o_(std::move(options)), rng_(o_.seed), model_(o_.plugged), gap_(1.0 / o_.faultEvery)
    {
        mount_.position = Vec3(0, o_.height, 0);
        nextFault_ = o_.faults.empty() ? 1e300 : gap_(rng_);
        if (!o_.stampsPath.isEmpty())
            stamps_.reserve(1 << 20);
        t0_ = o_.take.times.front();
        span_ = o_.take.times.back() - t0_ + 1.0 / o_.take.rate;
    }

    // Opens the pty behind the link and says where it is (the link on stdout).
    void open()
    {
        QString error;
        if (!pty_.open(&error))
            die(error);
        pointLink(o_.link, pty_.path);
        std::printf("%s\n", o_.link.c_str());
        std::fflush(stdout);
        std::fprintf(stderr, "kinegraph-fastrak-emu: %s -> %s; %d frames at %.0f Hz, speed %g\n", o_.link.c_str(),
                     pty_.path.c_str(), o_.take.frameCount(), o_.take.rate, o_.speed);
        nextDue_ = now();
    }

    void run()
    {
        while (!finished()) {
            serveHost();
            const unsigned active = model_.active();
            for (int k = model_.takeSingleRequests(); k > 0; --k)
                for (int s = 1; s <= 4; ++s)
                    if (active & (1u << (s - 1)))
                        sendRecord(s, active);
            if (!model_.continuous() || !active) {
                nextDue_ = now();
                continue;
            }
            streamDueRecords(active);
        }
    }

    // Lets the driver read the last records, prints what was sent (one JSON line),
    // writes --stamps and removes the link.
    void finish()
    {
        if (pty_.master >= 0)
            pty_.drain(2.0);
        std::printf("{\"sent\": %llu, \"good\": %llu, \"truncated\": %llu, \"station\": %llu, \"garbage_bytes\": %llu, "
                    "\"stalls\": %llu, \"disconnects\": %llu, \"commands\": %llu, \"unknown_commands\": %llu}\n",
                    (unsigned long long)sent_, (unsigned long long)good_, (unsigned long long)truncated_,
                    (unsigned long long)wrongStation_, (unsigned long long)garbageBytes_, (unsigned long long)stalls_,
                    (unsigned long long)disconnects_, (unsigned long long)model_.commands(),
                    (unsigned long long)model_.unknownCommands());
        std::fflush(stdout);
        if (!o_.stampsPath.isEmpty()) {
            FILE* f = std::fopen(o_.stampsPath.toLocal8Bit().constData(), "w");
            if (!f)
                die(QStringLiteral("--stamps %1: cannot write it").arg(o_.stampsPath));
            for (double t : stamps_)
                std::fprintf(f, "%.9f\n", t);
            std::fclose(f);
        }
        pty_.close();
        ::unlink(o_.link.c_str());
    }

private:
    // What a fault did to the record slot: the slot's good record still follows (Retry),
    // the slot was used (Advance), or the stream stopped for now (Stop: a disconnect).
    enum class FaultOutcome { Retry, Advance, Stop };

    void poseAt(int station, double t, Transform* out) const
    {
        t += o_.startAt;
        if (o_.loop)
            t = std::fmod(t, span_);
        auto after = std::upper_bound(o_.take.times.begin(), o_.take.times.end(), t0_ + t + 1e-9);
        const int frame = std::max(0, int(after - o_.take.times.begin()) - 1);
        *out = o_.take.samples[size_t(o_.column[size_t(station - 1)])][size_t(frame)].pose;
    }

    bool finished() const
    {
        return g_stop || (o_.maxRecords && sent_ >= o_.maxRecords) || (o_.maxDuration > 0 && deviceTime_ >= o_.maxDuration)
               || (!o_.loop && t0_ + o_.startAt + deviceTime_ > o_.take.times.back() + kSlot);
    }

    // Waits for the host's bytes until the next record is due and answers them.
    void serveHost()
    {
        pollfd pf{pty_.master, POLLIN, 0};
        const double wait = model_.continuous() ? std::max(0.0, nextDue_ - now()) : 0.02;
        ::poll(&pf, 1, int(std::ceil(wait * 1000)));
        std::uint8_t in[256];
        for (;;) {
            const ssize_t n = ::read(pty_.master, in, sizeof in);
            if (n <= 0)
                break;
            reply_.clear();
            model_.onHostBytes(in, std::size_t(n), &reply_);
            if (!reply_.empty())
                pty_.write(reinterpret_cast<const std::uint8_t*>(reply_.data()), reply_.size());
        }
    }

    // The station's record now, encoded in the format the driver configured; its length.
    int encode(int station)
    {
        PolhemusRecord r;
        r.station = station;
        Transform pose;
        poseAt(station, deviceTime_, &pose);
        worldToRecord(pose, model_.units(), mount_, &r);
        return fastrak::encodeRecord(model_.format(station), r, record_.data(), int(record_.size()));
    }

    bool sendRecord(int station, unsigned active)
    {
        const int n = encode(station);
        if (!pty_.write(record_.data(), std::size_t(n)))
            return false;
        if (!o_.stampsPath.isEmpty() && (active >> station) == 0 && stamps_.size() < stamps_.capacity())
            stamps_.push_back(now());
        ++sent_;
        ++good_;
        return true;
    }

    void nextSlot()
    {
        deviceTime_ += kSlot;
        nextDue_ += kSlot / o_.speed;
    }

    // Records due: one per slot, stations in turn; at most 256 at a time, so the
    // command side is not starved when far behind.
    void streamDueRecords(unsigned active)
    {
        int budget = 256;
        while (model_.continuous() && now() >= nextDue_ && budget-- > 0 && !finished()) {
            int station = 0;
            for (int k = 0; k < 4 && !station; ++k) {
                const int s = (nextStation_ + k) % 4 + 1;
                if (active & (1u << (s - 1))) {
                    station = s;
                    nextStation_ = s % 4;
                }
            }
            if (!afterFault_ && deviceTime_ >= nextFault_) {
                const FaultOutcome f = injectFault(station, active);
                if (f == FaultOutcome::Stop)
                    break;
                if (f == FaultOutcome::Advance)
                    nextSlot();
                continue;
            }
            if (!sendRecord(station, active))
                break;
            afterFault_ = false;
            nextSlot();
        }
    }

    FaultOutcome injectFault(int station, unsigned active)
    {
        const Fault f = o_.faults[std::uniform_int_distribution<std::size_t>(0, o_.faults.size() - 1)(rng_)];
        nextFault_ = deviceTime_ + gap_(rng_);
        afterFault_ = true;
        const int n = encode(station);
        switch (f) {
        case Garbage: {
            std::uint8_t noise[32];
            const int count = std::uniform_int_distribution<int>(1, 32)(rng_);
            for (int i = 0; i < count; ++i) {
                std::uint8_t b;
                do
                    b = std::uint8_t(rng_());
                while (b == '0' || b == '2');
                noise[i] = b;
            }
            pty_.write(noise, std::size_t(count));
            garbageBytes_ += std::uint64_t(count);
            return FaultOutcome::Retry;   // the record slot itself follows, good
        }
        case Truncate: {
            const int keep = std::uniform_int_distribution<int>(3, n - 2)(rng_);
            pty_.write(record_.data(), std::size_t(keep));
            ++sent_;
            ++truncated_;
            return FaultOutcome::Advance;
        }
        case Station: {
            // A station the driver did not activate (5..9, or an inactive 1..4).
            int bad = 5 + int(rng_() % 5);
            for (int s = 1; s <= 4; ++s)
                if (!(active & (1u << (s - 1))))
                    bad = s;
            record_[1] = std::uint8_t('0' + bad);
            pty_.write(record_.data(), std::size_t(n));
            ++sent_;
            ++wrongStation_;
            return FaultOutcome::Advance;
        }
        case Stall:
            ++stalls_;
            std::this_thread::sleep_for(std::chrono::duration<double>(o_.stallSeconds));
            nextDue_ = now();
            return FaultOutcome::Retry;
        default: {   // Disconnect
            pty_.drain(2.0);
            pty_.close();
            ++disconnects_;
            std::this_thread::sleep_for(std::chrono::duration<double>(o_.disconnectSeconds));
            QString error;
            if (!pty_.open(&error))
                die(error);
            pointLink(o_.link, pty_.path);
            model_.powerOn();   // a power cycle: configuration lost, polled mode
            nextDue_ = now();
            return FaultOutcome::Stop;
        }
        }
    }

    static constexpr double kSlot = 1.0 / fastrak::kSystemRateHz;   // device seconds per record slot

    EmuOptions o_;
    std::mt19937_64 rng_;
    fastrak::DeviceModel model_;
    std::exponential_distribution<double> gap_;
    Pty pty_;
    Transform mount_;
    double deviceTime_ = 0;   // advances one slot per record
    int nextStation_ = 0;     // index into the cycle
    double nextDue_ = 0;
    double nextFault_ = 1e300;
    bool afterFault_ = false;
    std::uint64_t sent_ = 0, good_ = 0, truncated_ = 0, wrongStation_ = 0, garbageBytes_ = 0, stalls_ = 0, disconnects_ = 0;
    std::string reply_;
    std::array<std::uint8_t, 256> record_{};
    std::vector<double> stamps_;   // --stamps: when each cycle's last record was written
    double t0_ = 0, span_ = 0;
};

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("kinegraph-fastrak-emu");
    QCommandLineParser p;
    addEmuOptions(p);
    p.process(app);
    Emulator emulator(emuOptionsFrom(p));
    emulator.open();
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);
    emulator.run();
    emulator.finish();
    return 0;
}
