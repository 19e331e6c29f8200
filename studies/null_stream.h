#pragma once
// A stream that discards what is written to it: where a caller asked for quiet.
#include <ostream>
#include <streambuf>

namespace chipdem::studies {

inline std::ostream& nullStream() {
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static NullBuffer buffer;
  static std::ostream stream(&buffer);
  return stream;
}

// `stream`, or the null stream when there is none.
inline std::ostream& orNullStream(std::ostream* stream) { return stream ? *stream : nullStream(); }

}  // namespace chipdem::studies
