// The ground station's sender bookkeeping (sender_book.hpp): each uav_id is bound to the
// writer of its first status; other writers are refused and counted per source; a new
// writer is bound only after the old one was lost (a restart).
#include <gtest/gtest.h>

#include "swarm/groundstation/sender_book.hpp"

namespace {

namespace gs = swarm::groundstation;

// A writer of participant `p` with entity id `e`.
gs::WriterId writer(int p, int e) {
  gs::WriterId w;
  w.guid[0] = static_cast<std::uint8_t>(p);
  w.guid[11] = 0x5a;
  w.guid[15] = static_cast<std::uint8_t>(e);
  return w;
}

TEST(SenderBook, BindsTheFirstStatusWriterAndRefusesOthersPerSource) {
  gs::SenderBook book(8);
  const gs::WriterId status = writer(1, 2), action = writer(1, 3);
  EXPECT_EQ(book.on_status(0, status), gs::StatusVerdict::kBound);
  EXPECT_EQ(book.on_status(0, status), gs::StatusVerdict::kAccepted);
  EXPECT_TRUE(book.action_ok(0, action));  // same participant, its action writer
  // A forger: its statuses and actions for uav 0 are refused, counted under its participant.
  EXPECT_EQ(book.on_status(0, writer(9, 2)), gs::StatusVerdict::kForeign);
  EXPECT_FALSE(book.action_ok(0, writer(9, 3)));
  EXPECT_FALSE(book.action_ok(0, writer(9, 3)));
  EXPECT_EQ(book.refused_statuses(), 1u);
  EXPECT_EQ(book.refused_actions(), 2u);
  ASSERT_EQ(book.sources().size(), 1u);
  EXPECT_EQ(book.sources()[0].uav, 0);
  EXPECT_EQ(book.sources()[0].statuses, 1u);
  EXPECT_EQ(book.sources()[0].actions, 2u);
  EXPECT_EQ(book.sources()[0].participant.participant_hex(), "0900000000000000000000" "5a");
  EXPECT_EQ(book.last_source_count(), 3u);
  // An id nobody announced is left to the mission to judge (unknown uav).
  EXPECT_TRUE(book.action_ok(5, writer(9, 3)));
  EXPECT_TRUE(book.action_ok(99, writer(9, 3)));
}

TEST(SenderBook, ALostWriterIsReplacedByTheNextOneAndAForgersLossIsIgnored) {
  gs::SenderBook book(8);
  const gs::WriterId old_w = writer(1, 2), new_w = writer(2, 2);
  book.on_status(1, old_w);
  EXPECT_TRUE(book.on_writer_lost(writer(9, 2)).empty());  // bound to nothing: no effect
  EXPECT_FALSE(book.lost(1));
  EXPECT_EQ(book.on_status(1, new_w), gs::StatusVerdict::kForeign);  // the old one lives
  EXPECT_EQ(book.on_writer_lost(old_w), std::vector<int>{1});
  EXPECT_TRUE(book.lost(1));
  EXPECT_EQ(book.on_status(1, new_w), gs::StatusVerdict::kRebound);
  EXPECT_FALSE(book.lost(1));
  EXPECT_FALSE(book.action_ok(1, writer(1, 3)));  // the old process no longer speaks for it
  EXPECT_TRUE(book.action_ok(1, writer(2, 3)));
  // Liveliness back on the same writer: held again.
  EXPECT_EQ(book.on_writer_lost(new_w), std::vector<int>{1});
  EXPECT_EQ(book.on_writer_back(new_w), std::vector<int>{1});
  EXPECT_TRUE(book.on_writer_back(new_w).empty());
}

// One onboard process hosting several UAVs (--uav 0-5) writes every status with one
// writer: when it dies, every UAV bound to it is open to a new writer, not only the first.
TEST(SenderBook, ALostWriterFreesEveryUavBoundToIt) {
  gs::SenderBook book(8);
  const gs::WriterId packed = writer(1, 2), other = writer(2, 2);
  for (int u = 0; u < 6; ++u) book.on_status(u, packed);
  book.on_status(6, other);
  EXPECT_EQ(book.on_writer_lost(packed), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  for (int u = 0; u < 6; ++u) {
    EXPECT_TRUE(book.lost(u)) << "uav " << u;
    EXPECT_EQ(book.on_status(u, writer(3, 2)), gs::StatusVerdict::kRebound) << "uav " << u;
  }
  EXPECT_FALSE(book.lost(6));  // another writer's UAV is untouched
}

TEST(SenderBook, SourcesAreBounded) {
  gs::SenderBook book(4, 2);
  book.on_status(0, writer(1, 2));
  for (int p = 10; p < 20; ++p) EXPECT_FALSE(book.action_ok(0, writer(p, 3)));
  EXPECT_EQ(book.sources().size(), 2u);
  EXPECT_EQ(book.refused_actions(), 10u);
  EXPECT_EQ(book.uncounted_sources(), 8u);
}

}  // namespace
