// The Session: stepping, what it reports, and live changes that equal scripted ones.
#include <formsim/scenarios/runner.hpp>
#include <formsim/scenarios/session.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using formsim::scenarios::Session;

// Five robots, one of them absent until it joins, two leaders; short enough to run often.
const std::string kBase = R"(
[scenario]
name = "session-test"
[simulation]
duration = 12.0
seed = 3
settle_time = 4.0
[trajectory]
kind = "circle"
radius = 0.9
speed = 0.05
rotation_rate = 0.03
[formation]
shape = "explicit"
offsets = [[-0.42, 0.42], [0.42, 0.42], [0.42, -0.42], [-0.42, -0.42], [0.0, 0.0]]
[[robots]]
id = 1
role = "leader"
start = [-0.57, 0.42, 0.0]
[[robots]]
id = 2
role = "leader"
start = [0.27, 0.42, 0.0]
[[robots]]
id = 3
role = "simple"
start = [0.27, -0.42, 0.0]
initial_estimate = [-0.02, 0.03, -0.02]
[[robots]]
id = 4
role = "intelligent"
start = [-0.57, -0.42, 0.0]
initial_estimate = [0.02, 0.02, 0.03]
[[robots]]
id = 5
role = "simple"
start = [1.2, -0.6, 2.4]
active = false
[estimation.graph]
edges = ["1<->2", "2->3", "1->4", "3<->4", "1->5", "3->5"]
[control.graph]
edges = ["1<->2", "2<->3", "3<->4", "4<->1", "5<->1", "5<->3"]
)";

// Live delays up to 0.5 s act exactly as the file's (SessionOptions::liveDelayHistory).
std::unique_ptr<Session> open(const std::string& text) {
  formsim::scenarios::SessionOptions options;
  options.liveDelayHistory = 0.5;
  auto opened = Session::fromText(text, "session-test.toml", {}, options);
  for (const auto& d : opened.diagnostics) ADD_FAILURE() << d.format();
  EXPECT_TRUE(opened.ok());
  return std::move(opened.session);
}

// One fault entry of every kind, the keys after `at` (the test puts `at` in).
struct KindCase {
  const char* kind;
  const char* keys;
};
const KindCase kEveryKind[] = {
    {"robot_loss", "targets = [1]\nmode = \"halt\"\nduration = 3.0"},
    {"link_dropout", "targets = [\"1->4\"]\nmode = \"bernoulli\"\nprobability = 0.6"},
    {"partition", "groups = [[1, 2], [3, 4]]\nduration = 2.5"},
    {"leader_switch", "from = 1\nto = 4"},
    {"leader_add", "targets = [3]"},
    {"leader_remove", "targets = [2]\nfollower_kind = \"simple\""},
    {"comm_delay", "targets = [\"robot:1\"]\ndelay = 0.15\njitter = 0.1"},
    {"byzantine_leader", "targets = [2]\nmode = \"noise\"\nvalue = [0.05, 0.05, 0.02]\nduration = 4.0"},
    {"sensor", "targets = [3]\ndrift = [0.01, 0.0, 0.002]\nnoise = [0.002, 0.002, 0.001]"},
    {"actuator", "targets = [4]\nwheel = \"left\"\ngain = 0.5"},
    {"robot_join", "targets = [5]"},
    {"role_change", "targets = [\"random:2\"]\nrole = \"leader\""},
};

std::string entry(const KindCase& c, const char* id) {
  return std::string("id = \"") + id + "\"\nkind = \"" + c.kind + "\"\n" + c.keys + "\n";
}

std::string runWhole(const std::string& text) {
  auto session = open(text);
  session->run();
  return session->digest();
}

TEST(Session, StepsSampleBySampleToTheEnd) {
  auto session = open(kBase);
  EXPECT_EQ(session->sample(), 0);
  EXPECT_DOUBLE_EQ(session->duration(), 12.0);
  ASSERT_TRUE(session->step());
  EXPECT_EQ(session->sample(), 1);
  EXPECT_DOUBLE_EQ(session->time(), 0.05);
  EXPECT_DOUBLE_EQ(session->lastRecord().t, 0.0);  // the record of the sample just done
  ASSERT_TRUE(session->runUntil(5.0));
  EXPECT_EQ(session->sample(), 100);
  EXPECT_TRUE(session->run());
  EXPECT_TRUE(session->finished());
  EXPECT_EQ(session->sample(), 240);
  EXPECT_FALSE(session->step());
}

TEST(Session, SteppedDigestEqualsTheRunnersAndItsEventsTheFile) {
  auto session = open(kBase + "[[faults]]\n" + entry(kEveryKind[0], "lost") + "at = 2.0\n");
  while (session->step()) {
  }
  auto loaded = Session::fromText(kBase + "[[faults]]\n" + entry(kEveryKind[0], "lost") + "at = 2.0\n", "x.toml");
  const std::string dir = ::testing::TempDir() + "/session_events";
  formsim::scenarios::ScenarioRunner runner(loaded.session->scenario());
  formsim::scenarios::RunOptions options;
  options.outDir = dir;
  const auto report = runner.run(options);
  ASSERT_TRUE(report.completed) << report.error;
  EXPECT_EQ(session->digest(), report.digest);
  std::ifstream in(dir + "/events.jsonl");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), session->events().size());
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i], session->events()[i].json);
  EXPECT_EQ(session->events()[1].type, "fault_start");
  EXPECT_EQ(session->events()[1].faultId, "lost");
  EXPECT_EQ(session->events()[1].targets, std::vector<std::string>{"1"});
  EXPECT_NE(session->summaryJson().find("\"digest\": \"" + report.digest + "\""), std::string::npos);
}

// A fault injected at time t gives exactly the digest of the same entry in the file with
// at = t: for every kind, injected on reaching t, and injected early for a later start.
TEST(Session, LiveInjectionEqualsTheScriptedFaultForEveryKind) {
  for (const KindCase& c : kEveryKind) {
    SCOPED_TRACE(c.kind);
    const std::string scripted = runWhole(kBase + "[[faults]]\n" + entry(c, "f") + "at = 4.0\n");
    EXPECT_NE(scripted, runWhole(kBase)) << "the fault changes nothing, so the test proves nothing";

    auto now = open(kBase);
    ASSERT_TRUE(now->runUntil(4.0));
    const auto injected = now->inject(entry(c, "f"));
    ASSERT_TRUE(injected.ok) << injected.message;
    EXPECT_DOUBLE_EQ(injected.t, 4.0);
    now->run();
    EXPECT_EQ(now->digest(), scripted);

    auto early = open(kBase);
    ASSERT_TRUE(early->runUntil(1.0));
    ASSERT_TRUE(early->inject(entry(c, "f"), 4.0).ok);
    early->run();
    EXPECT_EQ(early->digest(), scripted);
  }
}

TEST(Session, EndingAFaultEqualsADurationAndSetRoleARoleChange) {
  const std::string loss = "[[faults]]\nid = \"lost\"\nkind = \"robot_loss\"\ntargets = [1]\nat = 2.0\n";
  auto session = open(kBase + loss);
  ASSERT_TRUE(session->runUntil(5.0));
  ASSERT_TRUE(session->endFault("lost").ok);
  ASSERT_TRUE(session->setRole(4, formsim::engine::Role::kLeader, 6.0).ok);
  session->run();
  const std::string scripted =
      kBase + loss + "duration = 3.0\n[[faults]]\nid = \"role1_4_leader\"\nkind = \"role_change\"\n" +
      "targets = [4]\nrole = \"leader\"\nat = 6.0\n";
  EXPECT_EQ(session->digest(), runWhole(scripted));
  ASSERT_EQ(session->endedFileFaults().size(), 1u);
}

TEST(Session, HoldsOfTheReferenceEqualTrajectoryHolds) {
  auto session = open(kBase);
  ASSERT_TRUE(session->runUntil(3.0));
  ASSERT_TRUE(session->holdReference({0.2, 0.1}, 0.5).ok);
  ASSERT_TRUE(session->releaseReference(7.0).ok);
  session->run();
  const std::string scripted = kBase +
                               "[[trajectory.holds]]\nat = 3.0\nposition = [0.2, 0.1]\ntheta = 0.5\n"
                               "[[trajectory.holds]]\nat = 7.0\nrelease = true\n";
  EXPECT_EQ(session->digest(), runWhole(scripted));
  EXPECT_EQ(session->liveHolds().size(), 2u);
}

TEST(Session, RefusesLiveChangesItCannotMakeExactly) {
  auto session = open(kBase);
  ASSERT_TRUE(session->runUntil(3.0));
  const auto past = session->inject(entry(kEveryKind[0], "late"), 1.0);
  EXPECT_FALSE(past.ok);
  EXPECT_NE(past.message.find("before the next sample"), std::string::npos) << past.message;

  const auto bad = session->inject("id = \"x\"\nkind = \"robot_loss\"\ntargets = [9]\n");
  EXPECT_FALSE(bad.ok);
  ASSERT_FALSE(bad.diagnostics.empty());
  EXPECT_NE(bad.diagnostics[0].format().find("inject:"), std::string::npos) << bad.diagnostics[0].format();
  EXPECT_NE(bad.diagnostics[0].message.find("unknown robot id 9"), std::string::npos);

  ASSERT_TRUE(session->inject(entry(kEveryKind[0], "once")).ok);
  const auto twice = session->inject(entry(kEveryKind[0], "once"));
  EXPECT_FALSE(twice.ok);
  EXPECT_NE(twice.diagnostics.at(0).message.find("duplicate fault id"), std::string::npos);

  // A delay longer than the session keeps needs messages older than it kept.
  const auto delay = session->inject("id = \"d\"\nkind = \"comm_delay\"\ndelay = 1.0\n");
  EXPECT_FALSE(delay.ok);
  EXPECT_NE(delay.message.find("inject it to start at t >="), std::string::npos) << delay.message;
  EXPECT_FALSE(session->endFault("nope").ok);
  EXPECT_FALSE(session->setRole(42, formsim::engine::Role::kLeader).ok);
}

}  // namespace

namespace formsim::scenarios {
namespace {

// A topology change that leaves the estimator unstable (gamma = 8 after the leader is
// lost: spectral radius 1.058) is said when it happens, and summary.json marks the run
// diverged; the same run at gamma = 2 is not.
TEST(SessionDivergence, AnUnstableTopologyChangeIsWarnedAndTheRunMarkedDiverged) {
  const std::string file = std::string(FORMSIM_SCENARIO_DIR) + "/faults/leader_loss_single.toml";
  for (const double gamma : {8.0, 2.0}) {
    OpenResult opened = Session::open(file, std::vector<std::string>{"estimation.gamma=" + std::to_string(gamma)});
    ASSERT_TRUE(opened.ok());
    Session& s = *opened.session;
    s.runUntil(19.0);
    EXPECT_TRUE(s.takeNotices().empty());
    s.runUntil(21.0);
    const std::vector<std::string> notices = s.takeNotices();
    s.run();
    const std::string summary = s.summaryJson();
    if (gamma == 8.0) {
      ASSERT_EQ(notices.size(), 1u);
      EXPECT_NE(notices[0].find("t = 20 s: the estimation graph in effect now makes the sampled estimator diverge"),
                std::string::npos) << notices[0];
      EXPECT_NE(summary.find("\"diverged\": true"), std::string::npos);
      EXPECT_NE(summary.find("\"spectral_radius\": 1.058"), std::string::npos) << summary.substr(0, 600);
    } else {
      EXPECT_TRUE(notices.empty());
      EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace formsim::scenarios
