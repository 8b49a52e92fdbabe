// Navigate and reconnaissance in groups of three (swarm/world/groups.hpp) in swarm-trainer
// eval: the 3-UAV navigate actors fly any multiple of three UAVs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "swarm/plan/recon_config.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/trainer/recon_eval.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/world/config.hpp"

namespace st = swarm::trainer;
namespace sw = swarm::world;

namespace {

std::vector<swarm::policy::Actor> shipped_navigate() {
  std::vector<swarm::policy::Actor> v;
  for (int i = 0; i < 3; ++i) {
    v.push_back(swarm::policy::load_actor(swarm::policy::model_path(SWARM_SOURCE_DIR "/models/navigate", i)));
  }
  return v;
}

}  // namespace

TEST(TrainerEvalNavGroups, OneGroupFliesAsTheWholeWorld) {
  // Three UAVs in one group: the same episodes, bit for bit, as without groups.
  sw::MissionParams flat = sw::default_params(sw::Mission::kNavigate);
  sw::MissionParams grouped = flat;
  grouped.group_size = 3;
  const auto actors = shipped_navigate();
  st::JointPolicy a(actors), b(actors);
  for (std::uint64_t e = 0; e < 20; ++e) {
    const st::EpisodeStats x = st::rollout_episode(flat, a, 3, e);
    const st::EpisodeStats y = st::rollout_episode(grouped, b, 3, e);
    EXPECT_EQ(x.returns, y.returns) << "episode " << e;
    EXPECT_EQ(x.collisions, y.collisions);
  }
}

TEST(TrainerEvalNavGroups, SixUavReconnaissanceInTwoGroups) {
  const sw::MissionFile m = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/reconnaissance6_groups.yaml");
  ASSERT_EQ(m.params.group_size, 3);
  const auto spec = swarm::plan::recon_of(m);
  ASSERT_TRUE(spec.has_value());
  st::JointPolicy pol(shipped_navigate());
  const st::ReconEvalSummary s = st::evaluate_recon(m.params, *spec, pol, 7, 20, {}, m.success);
  // The 6-UAV actors reach about 0.05 of the plan; two groups of the 3-UAV actors about all of it.
  EXPECT_GT(s.ratio.mean, 0.9);
  EXPECT_EQ(s.group_size, 3);
  const nlohmann::json j = nlohmann::json::parse(st::recon_json(s));
  EXPECT_EQ(j.at("group_size"), 3);
  // A UAV lost: the others fly a re-plan in the same groups, landmarks matched again.
  const st::ReconEvalSummary lost = st::evaluate_recon(m.params, *spec, pol, 7, 10, {}, m.success, 2, 20);
  EXPECT_GT(lost.ratio.mean, 0.8);
  // Six actors (a 6-UAV model set) do not fly a mission in groups of three.
  auto six = shipped_navigate();
  for (int i = 0; i < 3; ++i) six.push_back(six[i]);
  st::JointPolicy wrong(six);
  EXPECT_THROW(st::evaluate_recon(m.params, *spec, wrong, 7, 1), std::invalid_argument);
}
