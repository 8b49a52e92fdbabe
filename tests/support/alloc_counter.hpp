// Counts heap allocations made while counting is on (global operator new is replaced in
// alloc_counter.cpp), to check that a loop's execution phase does not allocate.
#pragma once

#include <cstddef>

namespace swarm::test {

void start_counting_allocations();
// Stops counting; returns the number of allocations since start.
std::size_t stop_counting_allocations();

}  // namespace swarm::test
