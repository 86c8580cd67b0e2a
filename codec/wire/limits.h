// Bounds applied to every length and count read from the wire, before anything is allocated.
#pragma once

#include <cstdint>

namespace rlbridge::wire {

struct Limits {
  // payload_len of one frame. Far below memory; a 4-GiB claim is rejected from the header alone.
  std::uint32_t max_frame_bytes = 64u << 20;
  // numInts / numDoubles / numChars of one abstract type. The reference core allows exactly
  // 1,000,000 and rejects more (rlCopyBufferToADT); we default to the same bound.
  std::uint32_t max_count = 1'000'000;
  // Length of one string (task spec, message).
  std::uint32_t max_string_bytes = 16u << 20;
};

}  // namespace rlbridge::wire
