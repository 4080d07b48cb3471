// SPDX-License-Identifier: GPL-3.0-or-later
// LargeBlockAllocator (engine/core/large_block_allocator.hpp): small requests are plain heap
// blocks; large ones are aligned to a huge page (2 MiB) so the kernel can back them with huge
// pages; a freed large block is reused for the next request of its size (what makes a drag's
// trace copies cheap), and the pool of kept blocks never holds more than its budget. A Trace
// built on it still copies on write: a copy's rewrite leaves the original's rows alone.
#include <QTest>

#include <cstdint>
#include <vector>

#include "posturelab/core/large_block_allocator.hpp"
#include "posturelab/sim/trace.hpp"

using namespace posturelab;

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// Doubles in a block of `bytes`.
std::size_t doublesIn(std::size_t bytes) { return bytes / sizeof(double); }

}  // namespace

class TestLargeBlockAllocator : public QObject {
  Q_OBJECT

 private slots:
  void init() { releasePooledLargeBlocks(); }
  void cleanup() { releasePooledLargeBlocks(); }

  void smallBlocksAreOrdinaryAndNotPooled() {
    {
      std::vector<double, LargeBlockAllocator<double>> small(1000, 2.5);
      QCOMPARE(small[999], 2.5);
    }
    QCOMPARE(pooledLargeBlockBytes(), std::size_t{0});
  }

  void largeBlocksAreHugePageAligned() {
    LargeBlockAllocator<double> allocator;
    const std::size_t count = doublesIn(kLargeBlockBytes) + 123;
    double* block = allocator.allocate(count);
    QVERIFY(block != nullptr);
    QCOMPARE(reinterpret_cast<std::uintptr_t>(block) % kHugePage, std::uintptr_t{0});
    block[0] = 1.0;
    block[count - 1] = 2.0;  // the whole request is usable
    QCOMPARE(block[0] + block[count - 1], 3.0);
    allocator.deallocate(block, count);
  }

  void aFreedBlockServesTheNextRequestOfItsSize() {
    LargeBlockAllocator<double> allocator;
    const std::size_t count = doublesIn(std::size_t{18} << 20);
    double* first = allocator.allocate(count);
    allocator.deallocate(first, count);
    QCOMPARE(pooledLargeBlockBytes(), std::size_t{18} << 20);
    double* second = allocator.allocate(count);
    QCOMPARE(second, first);
    QCOMPARE(pooledLargeBlockBytes(), std::size_t{0});
    // Another size does not take it.
    allocator.deallocate(second, count);
    const std::size_t other = doublesIn(std::size_t{30} << 20);
    double* third = allocator.allocate(other);
    QVERIFY(third != first);
    QCOMPARE(pooledLargeBlockBytes(), std::size_t{18} << 20);
    allocator.deallocate(third, other);
  }

  void thePoolStaysWithinItsBudget() {
    LargeBlockAllocator<double> allocator;
    const std::size_t bytes = std::size_t{24} << 20;
    const std::size_t count = doublesIn(bytes);
    const int blocks = static_cast<int>(kLargeBlockPoolBytes / bytes) + 3;
    std::vector<double*> held;
    for (int k = 0; k < blocks; ++k) held.push_back(allocator.allocate(count));
    for (double* block : held) allocator.deallocate(block, count);
    QVERIFY(pooledLargeBlockBytes() <= kLargeBlockPoolBytes);
    QCOMPARE(pooledLargeBlockBytes(), kLargeBlockPoolBytes / bytes * bytes);
    releasePooledLargeBlocks();
    QCOMPARE(pooledLargeBlockBytes(), std::size_t{0});
  }

  void aLargeTraceStillCopiesOnWrite() {
    // 30 links, 10 001 rows: 18 MB, a large block.
    Trace original(30, 10001);
    for (int k = 0; k < 10001; ++k) original.appendRow()[kColT] = k * 1e-3;
    Trace copy = original;
    QCOMPARE(copy.row(5000), original.row(5000));  // shared
    copy.mutableRow(5000)[copy.collisionColumn()] = 1.0;
    QVERIFY(copy.row(5000) != original.row(5000));
    QCOMPARE_EQ(original.value(5000, original.collisionColumn()), 0.0);
    QCOMPARE(copy.value(5000, copy.collisionColumn()), 1.0);
    QCOMPARE(copy.value(10000, kColT), original.value(10000, kColT));
    // The rows were a large block: the copy's own block goes to the pool when it is freed.
    copy = Trace();
    QVERIFY(pooledLargeBlockBytes() >= std::size_t{18} << 20);
  }
};

QTEST_APPLESS_MAIN(TestLargeBlockAllocator)
#include "test_large_block_allocator.moc"
