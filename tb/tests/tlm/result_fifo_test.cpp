// The TLM targets' result FIFO: first in, first out through every pop size, while it compacts
// (a reader lagging behind a writer) and when it empties.
#include <gtest/gtest.h>

#include <normgen/tlm/register_target.hpp>

using normgen::tlm_model::ResultEntry;
using normgen::tlm_model::ResultFifo;

TEST(ResultFifo, FirstInFirstOutThroughCompactionAndClear) {
    ResultFifo fifo;
    long long pushed = 0, popped = 0;
    auto push = [&](int k) {
        for (int i = 0; i < k; ++i, ++pushed) fifo.push_back({{pushed, -pushed, 2 * pushed}, pushed});
    };
    auto pop = [&](std::size_t k) {
        for (std::size_t i = 0; i < k; ++i) {
            ASSERT_EQ(fifo[i].t, popped + static_cast<long long>(i));
            ASSERT_EQ(fifo[i].code[1], -(popped + static_cast<long long>(i)));
        }
        ASSERT_EQ(fifo.front().t, popped);
        fifo.pop_front(k);
        popped += static_cast<long long>(k);
    };
    for (int round = 0; round < 200; ++round) {  // the writer stays ahead: the head passes 1024, compacts
        push(37);
        pop(30);
        ASSERT_EQ(fifo.size(), static_cast<std::size_t>(pushed - popped));
    }
    pop(fifo.size());
    EXPECT_TRUE(fifo.empty());
    push(3);
    pop(1);
    fifo.clear();
    EXPECT_TRUE(fifo.empty());
    EXPECT_EQ(fifo.size(), 0u);
    push(2);
    popped = pushed - 2;
    pop(2);
    EXPECT_TRUE(fifo.empty());
}
