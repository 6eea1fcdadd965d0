// The graph rate: frames per second of graph time. One range, one default and one
// parser for every command and the editor, so a rate means the same everywhere and a
// bad one is refused (never replaced by a default).
//
// Where the rate comes from (first that applies): a command line's --rate, the graph
// file's "rate" (GraphDocument::rate), kDefaultGraphRate. A live source runs at its
// device's rate whatever the graph's is (it ticks the clock).
// Thread: any (pure functions).
#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace kg {

inline constexpr double kDefaultGraphRate = 60.0;   // Hz
inline constexpr double kMaxGraphRate = 10000.0;    // Hz; rates are in (0, kMaxGraphRate]

bool isGraphRate(double hz);   // finite, > 0 and <= kMaxGraphRate
// "a number of Hz in (0, 10000]": what the messages say a rate must be.
QString graphRateRule();
// `text` as a rate, or nullopt with *why ("'abc' is not a graph rate: ...").
std::optional<double> parseGraphRate(const QString& text, QString* why = nullptr);

// The frame of the take at `seconds` of graph time: what the transport and the
// viewport's HUD both show (not the count of frames the run has cooked, which grows
// on through loops and seeks). 0 when rate is not a graph rate.
std::int64_t frameAt(double seconds, double rate);

} // namespace kg
