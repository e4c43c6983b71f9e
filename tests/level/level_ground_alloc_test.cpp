// The World samples the ground once per tyre per tick, so a sample must not
// allocate. This file replaces the global operator new to count allocations,
// so it is a test binary of its own (level_ground_alloc_tests): the other
// tests keep the allocator that AddressSanitizer checks.
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"

TEST(LevelGroundAllocation, SampleDoesNotAllocate) {
    const traction::LevelGround ground(traction::loadLevel("city"));
    double sum = 0.0;
    const long before = traction::test::allocations();
    for (int i = 0; i < 10000; ++i) {
        const traction::GroundSample s = ground.sample({0.037 * i, 0.023 * i});
        sum += s.surface->adhesion;
    }
    EXPECT_EQ(traction::test::allocations() - before, 0);
    EXPECT_GT(sum, 0.0);
}
