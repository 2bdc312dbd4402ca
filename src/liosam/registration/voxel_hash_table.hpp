#pragma once
// A flat open-addressing hash table from voxel keys to int indices (linear probing,
// power-of-two capacity, load <= 1/2, backward-shift deletion). It replaces
// std::unordered_map on the knn hot path: one probe sequence in one contiguous array instead
// of a bucket array and a linked node per key (registration_benchmark: BM_KnnVoxelMap).
#include <cstdint>
#include <vector>

#include "liosam/core/huge_page_allocator.hpp"
#include "liosam/registration/voxel_key.hpp"

namespace liosam::registration {

class VoxelHashTable {
 public:
  static constexpr std::int32_t kAbsent = -1;

  /// Value stored for `key`, or kAbsent.
  std::int32_t find(const VoxelKey& key) const {
    if (slots_.empty()) return kAbsent;
    for (std::size_t i = home(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.value == kAbsent) return kAbsent;
      if (s.key == key) return s.value;
    }
  }

  /// Hints that `key` will be looked up soon: starts loading its first slot into the cache.
  void prefetch(const VoxelKey& key) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[home(key)]);
  }

  /// Sets the value of `key` (inserting it if absent); `value` must be >= 0.
  void set(const VoxelKey& key, std::int32_t value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    while (slots_[i].value != kAbsent && slots_[i].key != key) i = (i + 1) & mask_;
    if (slots_[i].value == kAbsent) ++size_;
    slots_[i] = {key, value};
  }

  /// The value of `key`, after inserting `value` for it if it was absent.
  std::int32_t emplace(const VoxelKey& key, std::int32_t value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    while (slots_[i].value != kAbsent && slots_[i].key != key) i = (i + 1) & mask_;
    if (slots_[i].value != kAbsent) return slots_[i].value;
    ++size_;
    slots_[i] = {key, value};
    return value;
  }

  /// Makes room for `count` keys without growing again.
  void reserve(std::size_t count) {
    while (2 * count > slots_.size()) grow();
  }

  /// Removes `key` if present.
  void erase(const VoxelKey& key) {
    if (slots_.empty()) return;
    std::size_t i = home(key);
    while (slots_[i].value != kAbsent && slots_[i].key != key) i = (i + 1) & mask_;
    if (slots_[i].value == kAbsent) return;
    // Backward shift: move later entries of the probe run into the hole when allowed.
    for (std::size_t j = (i + 1) & mask_; slots_[j].value != kAbsent; j = (j + 1) & mask_) {
      const std::size_t h = home(slots_[j].key);
      const bool movable = ((j - h) & mask_) >= ((j - i) & mask_);
      if (movable) {
        slots_[i] = slots_[j];
        i = j;
      }
    }
    slots_[i].value = kAbsent;
    --size_;
  }

  void clear() {
    slots_.clear();
    mask_ = 0;
    shift_ = 64;
    size_ = 0;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    VoxelKey key = VoxelKey::Zero();
    std::int32_t value = kAbsent;
  };

  /// Fibonacci hashing of the spatial hash: its high bits pick the slot, so keys that differ
  /// only in their high bits still spread over the table.
  std::size_t home(const VoxelKey& key) const {
    const std::uint64_t h = static_cast<std::uint64_t>(VoxelKeyHash{}(key));
    return static_cast<std::size_t>((h * 11400714819323198485ull) >> shift_);
  }

  void grow() {
    std::vector<Slot, HugePageAllocator<Slot>> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    mask_ = slots_.size() - 1;
    shift_ = 64;
    for (std::size_t n = slots_.size(); n > 1; n >>= 1) --shift_;
    size_ = 0;
    for (const Slot& s : old) {
      if (s.value != kAbsent) set(s.key, s.value);
    }
  }

  std::vector<Slot, HugePageAllocator<Slot>> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace liosam::registration
