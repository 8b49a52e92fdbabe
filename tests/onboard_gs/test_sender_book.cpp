// The ground station's sender bookkeeping (sender_book.hpp): each uav_id is bound to the
// writer of its first status; a second participant's claim is held until the bound writer
// is lost (a restart: the claimant is bound, its held samples used), the claimant is lost
// (withdrawn) or both are alive a claim window later (a conflict, reported once); other
// writers are refused and counted per source.
#include <gtest/gtest.h>

#include "swarm/groundstation/sender_book.hpp"

namespace {

namespace gs = swarm::groundstation;
namespace link = swarm::link;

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
  // A forger: once its claim is a conflict, its statuses and actions for uav 0 are
  // refused, counted under its participant.
  EXPECT_EQ(book.on_status(0, writer(9, 2)), gs::StatusVerdict::kClaimed);
  EXPECT_EQ(book.settle(gs::SenderBook::kClaimWindowNs).size(), 1u);
  EXPECT_EQ(book.on_status(0, writer(9, 2)), gs::StatusVerdict::kForeign);
  EXPECT_FALSE(book.action_ok(0, writer(9, 3)));
  EXPECT_FALSE(book.action_ok(0, writer(9, 3)));
  EXPECT_EQ(book.refused_statuses(), 2u);  // the held one and the later one
  EXPECT_EQ(book.refused_actions(), 2u);
  ASSERT_EQ(book.sources().size(), 1u);
  EXPECT_EQ(book.sources()[0].uav, 0);
  EXPECT_EQ(book.sources()[0].statuses, 2u);
  EXPECT_EQ(book.sources()[0].actions, 2u);
  EXPECT_EQ(book.sources()[0].participant.participant_hex(), "0900000000000000000000" "5a");
  EXPECT_EQ(book.last_source_count(), 4u);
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
  EXPECT_EQ(book.on_writer_lost(old_w), std::vector<int>{1});
  EXPECT_TRUE(book.lost(1));
  EXPECT_TRUE(book.promoted().empty());  // nobody claimed it: open to the next writer
  EXPECT_EQ(book.on_status(1, new_w), gs::StatusVerdict::kRebound);
  EXPECT_FALSE(book.lost(1));
  EXPECT_FALSE(book.action_ok(1, writer(1, 3)));  // the old process no longer speaks for it
  EXPECT_TRUE(book.action_ok(1, writer(2, 3)));
  // Liveliness back on the same writer: held again.
  EXPECT_EQ(book.on_writer_lost(new_w), std::vector<int>{1});
  EXPECT_EQ(book.on_writer_back(new_w), std::vector<int>{1});
  EXPECT_TRUE(book.on_writer_back(new_w).empty());
}

// A restart: the new process speaks (status, then its answer to the step in flight) while
// the old writer's lease still runs. Both are held, neither refused; when the old writer is
// lost the new one is bound and its held status and action are there to be used.
TEST(SenderBook, ARestartInsideTheOldLeaseIsHeldThenBoundWithItsAnswer) {
  gs::SenderBook book(8);
  const gs::WriterId old_w = writer(1, 2), new_w = writer(2, 2);
  book.on_status(1, old_w, {}, 0);
  link::AgentStatusMsg st;
  st.uav_id = 1;
  st.state = link::Lifecycle::kActive;
  st.detail = "new process";
  EXPECT_EQ(book.on_status(1, new_w, st, 100), gs::StatusVerdict::kClaimed);
  EXPECT_EQ(book.claims_pending(), 1);
  link::ActionMsg a;
  a.uav_id = 1;
  a.step = 7;
  a.ax = 0.25f;
  EXPECT_EQ(book.on_action(a, writer(2, 3)), gs::ActionVerdict::kHeld);
  EXPECT_EQ(book.on_action(a, writer(1, 3)), gs::ActionVerdict::kUse);  // still the bound one
  EXPECT_TRUE(book.settle(gs::SenderBook::kClaimWindowNs / 2).empty());  // inside the window
  EXPECT_EQ(book.on_writer_lost(old_w), std::vector<int>{1});
  EXPECT_EQ(book.promoted(), std::vector<int>{1});
  EXPECT_FALSE(book.lost(1));
  ASSERT_NE(book.held_status(1), nullptr);
  EXPECT_EQ(book.held_status(1)->detail, "new process");
  ASSERT_NE(book.held_action(1), nullptr);
  EXPECT_EQ(book.held_action(1)->step, 7);
  EXPECT_EQ(book.on_status(1, new_w, st, 200), gs::StatusVerdict::kAccepted);
  EXPECT_EQ(book.on_action(a, writer(2, 3)), gs::ActionVerdict::kUse);
  EXPECT_EQ(book.on_action(a, writer(1, 3)), gs::ActionVerdict::kRefused);
  EXPECT_EQ(book.claims_pending(), 0);
  EXPECT_TRUE(book.settle(10 * gs::SenderBook::kClaimWindowNs).empty());
  EXPECT_EQ(book.refused_statuses(), 0u);
}

// A conflict: two live participants claim uav 0 (neither writer is lost within the claim
// window). Declared once, naming both; the bound one keeps the UAV, the claimant is refused.
TEST(SenderBook, TwoLiveClaimantsAreAConflictDeclaredOnce) {
  gs::SenderBook book(8);
  const gs::WriterId real = writer(1, 2), other = writer(9, 2);
  book.on_status(0, real, {}, 0);
  EXPECT_EQ(book.on_status(0, other, {}, 10), gs::StatusVerdict::kClaimed);
  link::ActionMsg a;
  a.uav_id = 0;
  EXPECT_EQ(book.on_action(a, writer(9, 3)), gs::ActionVerdict::kHeld);
  EXPECT_EQ(book.on_action(a, writer(1, 3)), gs::ActionVerdict::kUse);  // the bound one answers
  EXPECT_TRUE(book.settle(gs::SenderBook::kClaimWindowNs).empty());    // 10 ns short
  const std::vector<gs::Conflict> c = book.settle(gs::SenderBook::kClaimWindowNs + 10);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].uav, 0);
  EXPECT_EQ(c[0].bound, real);
  EXPECT_EQ(c[0].claimant, other);
  EXPECT_TRUE(book.settle(3 * gs::SenderBook::kClaimWindowNs).empty()) << "declared twice";
  EXPECT_EQ(book.claims_pending(), 0);
  EXPECT_EQ(book.on_action(a, writer(9, 3)), gs::ActionVerdict::kRefused);
  EXPECT_EQ(book.on_action(a, writer(1, 3)), gs::ActionVerdict::kUse);
  EXPECT_EQ(book.on_status(0, other, {}, 20), gs::StatusVerdict::kForeign);
  // A claimant that dies inside the window is withdrawn: no conflict, nothing promoted.
  book.on_status(2, real, {}, 0);
  EXPECT_EQ(book.on_status(2, writer(7, 2), {}, 0), gs::StatusVerdict::kClaimed);
  const std::uint64_t refused = book.refused_statuses();
  EXPECT_TRUE(book.on_writer_lost(writer(7, 2)).empty());
  EXPECT_EQ(book.claims_pending(), 0);
  EXPECT_EQ(book.refused_statuses(), refused + 1) << "its held status is refused, counted";
  EXPECT_TRUE(book.settle(10 * gs::SenderBook::kClaimWindowNs).empty());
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
