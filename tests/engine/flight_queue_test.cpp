// FlightQueue (engine/src/flight_queue.hpp): a link's messages in flight, held in the link
// while they are few and on the heap past that, always in send order.
#include "flight_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

using formsim::engine::FlightQueue;

namespace {

std::vector<int> contents(const FlightQueue<int, 2>& queue) { return {queue.begin(), queue.end()}; }

}  // namespace

TEST(FlightQueue, KeepsSendOrderInsideAndPastItsInlineRoom) {
  FlightQueue<int, 2> queue;
  EXPECT_TRUE(queue.empty());
  queue.push_back(1);
  queue.push_back(2);
  EXPECT_EQ(contents(queue), (std::vector<int>{1, 2}));
  queue.push_back(3);  // past the inline room: all three move to the heap, in order
  queue.push_back(4);
  EXPECT_EQ(contents(queue), (std::vector<int>{1, 2, 3, 4}));
  queue.push_front(0);
  EXPECT_EQ(contents(queue), (std::vector<int>{0, 1, 2, 3, 4}));
  queue.eraseIf([](int m) { return m % 2 == 1; });
  EXPECT_EQ(contents(queue), (std::vector<int>{0, 2, 4}));
  queue.eraseIf([](int) { return true; });
  EXPECT_TRUE(queue.empty());
  queue.push_back(7);  // an emptied queue is back in the link
  queue.push_front(6);
  EXPECT_EQ(contents(queue), (std::vector<int>{6, 7}));
  queue.eraseIf([](int m) { return m == 6; });
  EXPECT_EQ(contents(queue), (std::vector<int>{7}));
  queue.clear();
  EXPECT_EQ(queue.size(), 0u);
}

TEST(FlightQueue, EraseFrontDropsTheOldestInBothPlaces) {
  FlightQueue<int, 2> queue;
  queue.push_back(1);
  queue.push_back(2);
  queue.eraseFront(1);
  EXPECT_EQ(contents(queue), (std::vector<int>{2}));
  for (int m = 3; m <= 6; ++m) queue.push_back(m);  // now on the heap
  queue.eraseFront(2);
  EXPECT_EQ(contents(queue), (std::vector<int>{4, 5, 6}));
  queue.eraseFront(7);  // more than it holds: empty, and back in place
  EXPECT_TRUE(queue.empty());
  queue.push_back(8);
  EXPECT_EQ(contents(queue), (std::vector<int>{8}));
}
