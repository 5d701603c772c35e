#include "autonomy/perception/cell_table.h"

#include <algorithm>
#include <utility>

namespace lander::perception {
namespace {

size_t Hash(uint64_t key, size_t mask) {
  return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
}

}  // namespace

uint64_t CellTable::Key(int64_t ix, int64_t iy, int64_t iz) {
  // 21 bits a coordinate: +-2^20 cells, i.e. +-262 km at 0.25 m
  constexpr int64_t kBias = 1 << 20;
  constexpr uint64_t kMask = (1ull << 21) - 1;
  return (static_cast<uint64_t>(ix + kBias) & kMask) << 42 |
         (static_cast<uint64_t>(iy + kBias) & kMask) << 21 |
         (static_cast<uint64_t>(iz + kBias) & kMask);
}

void CellTable::Clear() {
  if (slots_.empty()) slots_.resize(1 << 14);
  std::fill(slots_.begin(), slots_.end(), Slot{});
  used_ = 0;
}

void CellTable::Grow() {
  std::vector<Slot> old(slots_.size() * 2);
  std::swap(old, slots_);
  const size_t mask = slots_.size() - 1;
  for (const Slot& s : old) {
    if (s.item < 0) continue;
    size_t i = Hash(s.key, mask);
    while (slots_[i].item >= 0) i = (i + 1) & mask;
    slots_[i] = s;
  }
}

void CellTable::Offer(int64_t ix, int64_t iy, int64_t iz, int item, float cost) {
  if (slots_.empty()) Clear();
  const uint64_t key = Key(ix, iy, iz);
  size_t mask = slots_.size() - 1;
  size_t i = Hash(key, mask);
  while (slots_[i].item >= 0) {
    if (slots_[i].key == key) {
      if (cost < slots_[i].cost) {
        slots_[i].item = item;
        slots_[i].cost = cost;
      }
      return;
    }
    i = (i + 1) & mask;
  }
  slots_[i] = {key, item, cost, static_cast<int>(used_)};
  if (++used_ * 2 > slots_.size()) Grow();
}

std::vector<int> CellTable::Items() const {
  std::vector<std::pair<int, int>> kept;
  kept.reserve(used_);
  for (const Slot& s : slots_)
    if (s.item >= 0) kept.emplace_back(s.order, s.item);
  std::sort(kept.begin(), kept.end());
  std::vector<int> items;
  items.reserve(kept.size());
  for (const auto& [order, item] : kept) items.push_back(item);
  return items;
}

}  // namespace lander::perception
