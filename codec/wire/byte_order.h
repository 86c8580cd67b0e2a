// Big-endian loads and stores (the wire's byte order, PROTOCOL.md §3), for the codec's own use.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace rlbridge::wire::detail {

inline std::uint32_t LoadBe32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap32(v);
  return v;
}
inline std::uint64_t LoadBe64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap64(v);
  return v;
}
inline void StoreBe32(std::uint8_t* p, std::uint32_t v) {
  if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap32(v);
  std::memcpy(p, &v, 4);
}
inline void StoreBe64(std::uint8_t* p, std::uint64_t v) {
  if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap64(v);
  std::memcpy(p, &v, 8);
}
inline double LoadBeDouble(const std::uint8_t* p) { return std::bit_cast<double>(LoadBe64(p)); }
inline void StoreBeDouble(std::uint8_t* p, double d) { StoreBe64(p, std::bit_cast<std::uint64_t>(d)); }

}  // namespace rlbridge::wire::detail
