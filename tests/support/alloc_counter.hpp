// Counts heap allocations made while counting is on (every path: malloc and the rest of
// the C allocation functions, every operator new, Eigen; see alloc_counter.cpp), to check
// that a loop's execution phase does not allocate. tests/support/test_alloc_counter.cpp
// proves each path is seen.
#pragma once

#include <cstddef>

namespace swarm::test {

void start_counting_allocations();
// Stops counting; returns the number of allocations since start.
std::size_t stop_counting_allocations();
// The largest single allocation (bytes requested) in the last counting window.
std::size_t largest_allocation_bytes();
// False if the counter could not hook the allocator (a sanitizer refused the hook).
bool allocation_counter_ready();

}  // namespace swarm::test
