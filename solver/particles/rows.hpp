#pragma once
// Which particles a pass updates: all of them (global time steps), or, with individual time
// steps, the active ones: those whose step ends at the current time. Pair passes loop over the
// rows and read any neighbour; what they write belongs to the row's particle only.
#include <cstddef>
#include <cstdint>

namespace isph {

struct Rows {
  const std::uint32_t* list = nullptr;  // ascending particle indices; nullptr: all particles
  std::int64_t count = 0;
  const std::uint8_t* mask = nullptr;   // with a list: mask[i] != 0 for the listed particles

  static Rows all(std::size_t n) noexcept { return {nullptr, static_cast<std::int64_t>(n)}; }
  bool everyone() const noexcept { return list == nullptr; }
  bool contains(std::size_t i) const noexcept { return mask == nullptr || mask[i] != 0; }
  std::size_t operator[](std::int64_t r) const noexcept {
    return list ? list[r] : static_cast<std::size_t>(r);
  }
};

}  // namespace isph
