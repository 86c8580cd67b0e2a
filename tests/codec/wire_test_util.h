// Helpers shared by the wire tests: hand-written frames as hex, and frames from a byte string.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "codec/wire/frame_decoder.h"

namespace rlbridge::wire::testing {

// "00000006 00000018 ..." -> bytes; spaces are for the reader and ignored.
inline std::vector<std::uint8_t> Hex(std::string_view text) {
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    throw std::invalid_argument("not a hex digit");
  };
  std::vector<std::uint8_t> bytes;
  int high = -1;
  for (char c : text) {
    if (c == ' ') continue;
    if (high < 0) {
      high = nibble(c);
    } else {
      bytes.push_back(static_cast<std::uint8_t>(high * 16 + nibble(c)));
      high = -1;
    }
  }
  if (high >= 0) throw std::invalid_argument("odd number of hex digits");
  return bytes;
}

inline std::vector<std::uint8_t> ToVector(std::span<const std::uint8_t> bytes) { return {bytes.begin(), bytes.end()}; }

// Runs whole-stream bytes through a FrameDecoder and returns its single frame; `decoder` must
// outlive the frame's payload view.
inline Frame OnlyFrame(FrameDecoder& decoder, std::span<const std::uint8_t> bytes) {
  decoder.Feed(bytes);
  auto frame = decoder.Next();
  if (!frame) throw std::runtime_error("no complete frame in the bytes");
  return *frame;
}

}  // namespace rlbridge::wire::testing
