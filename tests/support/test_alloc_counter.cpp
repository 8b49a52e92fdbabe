// The allocation counter sees every allocation path, Eigen's temporaries included; the
// no-allocation tests of the loops rely on it.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "alloc_counter.hpp"

namespace swarm::test {
namespace {

// Stores each pointer where the optimiser must assume it is read, so no allocation under
// test can be elided.
void* volatile g_sink = nullptr;

template <typename F>
std::size_t count(F&& f) {
  start_counting_allocations();
  f();
  return stop_counting_allocations();
}

struct alignas(64) Wide {
  float x[16];
};

TEST(AllocationCounter, IsReady) { ASSERT_TRUE(allocation_counter_ready()); }

TEST(AllocationCounter, SeesEveryCAllocationFunction) {
  EXPECT_EQ(count([] { g_sink = std::malloc(24); }), 1u);
  std::free(g_sink);
  EXPECT_EQ(count([] { g_sink = std::calloc(3, 8); }), 1u);
  void* p = g_sink;
  EXPECT_EQ(count([&] { g_sink = std::realloc(p, 4096); }), 1u);
  std::free(g_sink);
  EXPECT_EQ(count([] { g_sink = std::aligned_alloc(64, 256); }), 1u);
  std::free(g_sink);
  void* q = nullptr;
  EXPECT_EQ(count([&] { ASSERT_EQ(posix_memalign(&q, 64, 100), 0); g_sink = q; }), 1u);
  std::free(q);
}

TEST(AllocationCounter, RecordsTheLargestAllocation) {
  EXPECT_EQ(count([] {
              g_sink = std::malloc(12345);
              std::free(g_sink);
              g_sink = std::malloc(10);
            }),
            2u);
  EXPECT_EQ(largest_allocation_bytes(), 12345u);
  std::free(g_sink);
}

TEST(AllocationCounter, SeesEveryOperatorNew) {
  EXPECT_EQ(count([] { g_sink = new int(1); }), 1u);
  delete static_cast<int*>(g_sink);
  EXPECT_EQ(count([] { g_sink = new int[7]; }), 1u);
  delete[] static_cast<int*>(g_sink);
  EXPECT_EQ(count([] { g_sink = new (std::nothrow) double(2.0); }), 1u);
  delete static_cast<double*>(g_sink);
  EXPECT_EQ(count([] { g_sink = new Wide; }), 1u);  // aligned operator new
  delete static_cast<Wide*>(g_sink);
  EXPECT_EQ(count([] { g_sink = new Wide[3]; }), 1u);
  delete[] static_cast<Wide*>(g_sink);
  std::vector<float> v;
  EXPECT_EQ(count([&] { v.reserve(100); g_sink = v.data(); }), 1u);
  EXPECT_EQ(count([&] { v.assign(50, 1.0f); }), 0u);  // within capacity
}

// Eigen allocates with malloc (aligned by hand), not operator new: the old counter, which
// replaced only operator new, reported 0 here.
TEST(AllocationCounter, SeesAnEigenTemporary) {
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(32, 32);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(32, 32);
  Eigen::MatrixXf c(32, 32);
  // c = a * b may alias, so Eigen evaluates the product into a heap temporary first.
  EXPECT_GE(count([&] { c = a * b; g_sink = c.data(); }), 1u);
  // noalias() writes the product straight into c: nothing allocated.
  EXPECT_EQ(count([&] { c.noalias() = a * b; g_sink = c.data(); }), 0u);
  const Eigen::VectorXf x = Eigen::VectorXf::Random(32);
  EXPECT_EQ(count([&] {
              Eigen::VectorXf y = a * x;  // a new dynamic-size vector
              g_sink = y.data();
            }),
            1u);
}

}  // namespace
}  // namespace swarm::test
