#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lander::perception {

// keeps, for each integer 3D cell, the one item with the smallest cost: an open-addressing hash
// table, because a frame offers ~10^5 candidates and std::unordered_map would cost more than the
// whole costmap pipeline. ties keep the first item offered (raster order: deterministic).
class CellTable {
 public:
  void Clear();
  void Offer(int64_t ix, int64_t iy, int64_t iz, int item, float cost);
  // the kept items, in the order their cells were first seen
  std::vector<int> Items() const;
  size_t size() const { return used_; }
  size_t bytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    uint64_t key = 0;
    int item = -1;  // -1: empty
    float cost = 0.0f;
    int order = 0;  // when the cell was first seen
  };
  void Grow();
  static uint64_t Key(int64_t ix, int64_t iy, int64_t iz);

  std::vector<Slot> slots_;
  size_t used_ = 0;
};

}  // namespace lander::perception
