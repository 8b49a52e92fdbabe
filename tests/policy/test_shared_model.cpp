// A shared actor (issue 19: DIR/shared.actor, role shared) flies every UAV of a navigate
// mission of any N that observes what it was trained on; its mission_config says what that
// is, and a mission observing otherwise is refused with both observations named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "swarm/policy/actor.hpp"
#include "swarm/policy/model_set.hpp"
#include "swarm/world/config.hpp"

namespace world = swarm::world;
using namespace swarm::policy;

namespace {

world::Observation local(int k, int m, double r) {
  world::Observation o;
  o.kind = world::ObservationKind::kLocal;
  o.neighbours = k;
  o.landmarks = m;
  o.range = r;
  return o;
}

world::MissionParams navigate(int n, const world::Observation& o) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = n;
  p.num_landmarks = n;
  p.observation = o;
  return p;
}

// A random shared actor trained, as it were, at `trained`'s N and observation.
Actor shared_actor(const world::MissionParams& trained) {
  ActorMeta m;
  m.mission = "navigate";
  m.role = kSharedRole;
  m.num_agents = trained.num_uavs;
  m.obs_dim = world::obs_dim(trained, 0);
  m.obs_layout = world::obs_layout(trained, 0);
  m.algorithm = "random";
  m.mission_config = world::mission_yaml(trained, "unit test");
  return make_actor(m, {8}, 3);
}

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("swarm-shared-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string fit_refusal(const std::string& file, const world::MissionParams& p) {
  try {
    require_shared_fit(file, p, "m.yaml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SharedModel, ObservationComesFromItsMissionConfig) {
  const Actor a = shared_actor(navigate(6, local(5, 6, 3.0)));
  EXPECT_EQ(a.meta.obs_dim, 4 + 5 * 5 + 3 * 6);
  EXPECT_EQ(shared_observation(a.meta, "x.actor"), local(5, 6, 3.0));
  EXPECT_NO_THROW(validate_actor(a, "x.actor"));
}

TEST(SharedModel, MissionConfigOfTheFullObservationIsRefused) {
  Actor a = shared_actor(navigate(3, local(2, 2, 1.0)));
  a.meta.mission_config = world::mission_yaml(navigate(3, world::Observation{}), "full");
  try {
    validate_actor(a, "x.actor");
    FAIL() << "accepted a shared actor of the full observation";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("x.actor: a shared actor is trained on the local observation"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("observes full"), std::string::npos) << e.what();
  }
}

TEST(SharedModel, ObsDimOtherThanItsObservationsIsRefused) {
  Actor a = shared_actor(navigate(3, local(2, 2, 1.0)));
  a.meta.mission_config = world::mission_yaml(navigate(3, local(3, 2, 1.0)), "k=3");
  try {
    (void)shared_observation(a.meta, "x.actor");
    FAIL() << "accepted obs_dim 20 for neighbours=3";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("obs_dim 20"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has 25"), std::string::npos) << e.what();
  }
}

TEST(SharedModel, UnparsableMissionConfigIsRefusedNamingTheFile) {
  Actor a = shared_actor(navigate(3, local(2, 2, 1.0)));
  a.meta.mission_config = "mission: [";
  try {
    (void)shared_observation(a.meta, "x.actor");
    FAIL() << "accepted a mission_config that does not parse";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("x.actor: mission_config", 0), 0u) << e.what();
  }
}

TEST(SharedModel, FitsAnySwarmSizeObservingTheSame) {
  const std::string dir = temp_dir("anyn");
  save_actor(shared_model_path(dir), shared_actor(navigate(3, local(5, 6, 3.0))));
  ASSERT_EQ(shared_model_in(dir), shared_model_path(dir));
  for (int n : {1, 3, 12, 30, 100}) {
    EXPECT_EQ(fit_refusal(shared_model_path(dir), navigate(n, local(5, 6, 3.0))), "") << n;
  }
  std::filesystem::remove_all(dir);
}

TEST(SharedModel, AnotherObservationIsRefusedNamingBoth) {
  const std::string dir = temp_dir("other");
  save_actor(shared_model_path(dir), shared_actor(navigate(3, local(5, 6, 3.0))));
  const std::string trained = world::to_string(local(5, 6, 3.0));
  for (const world::Observation& o : {local(4, 6, 3.0), local(5, 6, 2.5), world::Observation{}}) {
    const std::string why = fit_refusal(shared_model_path(dir), navigate(12, o));
    EXPECT_NE(why.find("trained observing " + trained), std::string::npos) << why;
    EXPECT_NE(why.find("m.yaml observes " + world::to_string(o)), std::string::npos) << why;
    EXPECT_EQ(why.rfind(shared_model_path(dir), 0), 0u) << why;
  }
  world::MissionParams roundup = world::default_params(world::Mission::kRoundup);
  EXPECT_NE(fit_refusal(shared_model_path(dir), roundup).find("flies navigate"), std::string::npos);
  world::MissionParams groups = navigate(6, world::Observation{});
  groups.group_size = 3;
  EXPECT_NE(shared_refusal(local(5, 6, 3.0), groups, "g.yaml").find("without groups"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SharedModel, PerUavFolderHasNoSharedActorAndBothAreRefused) {
  const std::string dir = temp_dir("both");
  EXPECT_EQ(shared_model_in(dir), "");
  ActorMeta m;
  m.mission = "navigate";
  m.role = "uav";
  m.num_agents = 3;
  m.obs_dim = 18;
  save_actor(model_path(dir, 0), make_actor(m, {8}, 1));
  EXPECT_EQ(shared_model_in(dir), "");
  save_actor(shared_model_path(dir), shared_actor(navigate(3, local(5, 6, 3.0))));
  try {
    (void)shared_model_in(dir);
    FAIL() << "a folder with both kinds was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("both shared.actor and agent0.actor"), std::string::npos) << e.what();
  }
  // A per-UAV actor is not a shared one.
  EXPECT_NE(fit_refusal(model_path(dir, 0), navigate(3, local(5, 6, 3.0))).find("role uav, not shared"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}
