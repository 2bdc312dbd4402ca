#include "liosam/core/huge_page_allocator.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

namespace liosam {
namespace {

TEST(HugePageAllocator, LargeBlocksAreAlignedToHugePagesAndHoldTheirData) {
  std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> v(3'000'000);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % HugePageAllocator<int>::kHugePage, 0u);
  std::iota(v.begin(), v.end(), 0u);
  v.resize(5'000'000, 7u);  // grows through a second large block
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % HugePageAllocator<int>::kHugePage, 0u);
  EXPECT_EQ(v[2'999'999], 2'999'999u);
  EXPECT_EQ(v[4'999'999], 7u);
}

TEST(HugePageAllocator, SmallBlocksAreOrdinaryAllocations) {
  std::vector<int, HugePageAllocator<int>> v;
  for (int i = 0; i < 1000; ++i) v.push_back(i);  // many small blocks, freed as they grow
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), 0), 999 * 1000 / 2);
  v.clear();
  v.shrink_to_fit();
  EXPECT_TRUE(v.empty());
}

}  // namespace
}  // namespace liosam
