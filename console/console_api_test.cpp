// The console's API over real HTTP on a free loopback port, on the simulator robot with fake
// passes (what is tested is the API, not navigation): every command and refusal code, bad
// requests, route names that would leave the map folder, tokens and read-only.
#include <gtest/gtest.h>

#include <fstream>

#include "console/testing/console_fixture.hpp"
#include "vtr/runtime/testing/fake_passes.hpp"

namespace vtr::console {
namespace {

namespace fs = std::filesystem;
using serialize::Json;
using testing::ConsoleHarness;
using testing::Reply;

void expectRefused(const Reply& r, int status, const std::string& code) {
  EXPECT_EQ(r.status, status) << r.body.dump();
  EXPECT_EQ(r.body.value("accepted", true), false) << r.body.dump();
  EXPECT_EQ(r.body.value("code", ""), code) << r.body.dump();
  EXPECT_FALSE(r.body.value("reason", "").empty());
}

void expectAccepted(const Reply& r) {
  EXPECT_EQ(r.status, 200) << r.body.dump();
  EXPECT_EQ(r.body.value("accepted", false), true) << r.body.dump();
}

Json cmd(const std::string& name, Json extra = Json::object()) {
  extra["command"] = name;
  return extra;
}

TEST(ConsoleApi, EveryCommandAndEveryRefusalCode) {
  const fs::path maps = testing::testFolder("commands");
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  const Reply state = c.get("/api/state");
  ASSERT_EQ(state.status, 200);
  EXPECT_EQ(state.body["mode"], "idle");
  EXPECT_TRUE(state.body["robot"].is_object());
  const Reply teach = c.post(cmd("teach", {{"route", "r1"}}));
  expectAccepted(teach);
  EXPECT_EQ(teach.body["pass_id"], 1);
  expectRefused(c.post(cmd("teach", {{"route", "r2"}})), 409, "busy");
  expectRefused(c.post(cmd("repeat", {{"route", "r1"}})), 409, "busy");
  expectRefused(c.post(cmd("reset", {{"lateral_m", 0.2}})), 409, "busy");
  expectRefused(c.post(cmd("resume")), 409, "not_paused");
  expectAccepted(c.post(cmd("end_teach")));
  expectRefused(c.post(cmd("end_teach")), 409, "not_teaching");
  expectRefused(c.post(cmd("cancel_teach")), 409, "not_teaching");
  expectRefused(c.post(cmd("pause")), 409, "nothing_to_pause");
  expectRefused(c.post(cmd("stop")), 409, "nothing_to_stop");
  expectRefused(c.post(cmd("turn_back")), 409, "not_repeating");
  expectRefused(c.post(cmd("repeat", {{"route", "nowhere"}})), 409, "no_such_route");
  expectRefused(c.post(cmd("teach", {{"route", "r1"}})), 409, "route_exists");
  const Reply repeat = c.post(cmd("repeat", {{"route", "r1"}, {"reverse", true}}));
  expectAccepted(repeat);
  EXPECT_EQ(repeat.body["pass_id"], 2);
  expectAccepted(c.post(cmd("pause")));
  expectRefused(c.post(cmd("pause")), 409, "already_paused");
  EXPECT_EQ(c.get("/api/state").body["mode"], "paused");
  expectAccepted(c.post(cmd("resume")));
  expectAccepted(c.post(cmd("stop", {{"reason", "test"}})));
  const Reply stopped = c.get("/api/state");
  EXPECT_EQ(stopped.body["mode"], "stopped");
  EXPECT_EQ(stopped.body["last_outcome"]["pass_id"], 2);
  EXPECT_EQ(stopped.body["last_outcome"]["kind"], "stopped");
  EXPECT_EQ(stopped.body["last_outcome"]["code"], "operator");
  EXPECT_DOUBLE_EQ(stopped.body["command"]["v"].get<double>(), 0.0);
  EXPECT_EQ(stopped.body["last_refusal"]["code"], "already_paused");
  expectAccepted(c.post(cmd("teach", {{"route", "r1"}, {"replace", true}})));
  expectAccepted(c.post(cmd("cancel_teach", {{"discard", true}})));
  expectAccepted(c.post(cmd("reset", {{"lateral_m", 0.3}, {"heading_deg", 5}, {"at", "end"}})));
  expectAccepted(
      c.post(cmd("changes", {{"list", Json::array({"lighting", "gravel"})}, {"seed", 4}})));
  EXPECT_EQ(c.get("/api/state").body["robot"]["pending_changes"], "lighting,gravel");
  expectAccepted(c.post(cmd("teleop", {{"v", 0.2}, {"omega", 0.1}})));
  expectRefused(c.post(cmd("changes", {{"list", "sunburn"}})), 400, "bad_field");
  expectRefused(c.post(cmd("teleop", {{"v", 5.0}})), 400, "bad_field");
  expectRefused(c.post(cmd("reset", {{"at", "middle"}})), 400, "bad_field");
  const Reply passes = c.get("/api/passes");
  ASSERT_EQ(passes.status, 200);
  EXPECT_GE(passes.body["passes"].size(), 2u);
  EXPECT_EQ(c.get("/api/passes/2/track").status, 200);
  EXPECT_EQ(c.get("/api/passes/99/track").status, 404);
  EXPECT_EQ(c.get("/api/passes/x/track").status, 400);
  fs::remove_all(maps);
}

TEST(ConsoleApi, MalformedRequestsAre4xxAndLeaveThePassAlone) {
  const fs::path maps = testing::testFolder("bad");
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  expectAccepted(c.post(cmd("teach", {{"route", "keep"}})));
  expectRefused(c.postText("{\"command\": "), 400, "bad_json");
  expectRefused(c.postText("[1, 2]"), 400, "bad_request");
  expectRefused(c.postText("{\"route\": \"x\"}"), 400, "bad_request");
  expectRefused(c.post(cmd("fly")), 400, "unknown_command");
  expectRefused(c.post(cmd("teach", {{"route", 5}})), 400, "bad_field");
  expectRefused(c.post(cmd("repeat", {{"route", "keep"}, {"reverse", "yes"}})), 400, "bad_field");
  expectRefused(c.post(cmd("teach")), 400, "bad_field");
  const std::string big(10 * 1024 * 1024, 'x');  // 10 MB
  const Reply huge = c.postText("{\"command\": \"stop\", \"reason\": \"" + big + "\"}");
  EXPECT_EQ(huge.status, 413);
  EXPECT_EQ(c.get("/api/nothing").status, 404);
  const Reply state = c.get("/api/state");
  EXPECT_EQ(state.body["mode"], "teaching") << "no bad request touched the pass";
  EXPECT_EQ(state.body["pass_id"], 1);
  fs::remove_all(maps);
}

TEST(ConsoleApi, RouteNamesThatLeaveTheMapFolderAre400AndWriteNothing) {
  const fs::path root = testing::testFolder("names");
  const fs::path maps = root / "maps";
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  for (const std::string& name :
       std::vector<std::string>{"../x", "/tmp/vtr-console-abs", "a/b", "..", ".x", "x.vtrmap",
                                "a b", std::string(101, 'n')}) {
    expectRefused(c.post(cmd("teach", {{"route", name}, {"replace", true}})), 400, "invalid_name");
    expectRefused(c.post(cmd("repeat", {{"route", name}})), 400, "invalid_name");
  }
  EXPECT_EQ(c.get("/api/routes/a%20b").status, 400);
  const int up = c.get("/api/routes/..%2Fx").status;
  EXPECT_TRUE(up == 400 || up == 404) << up;
  EXPECT_EQ(c.get("/api/routes/nowhere").status, 404);
  EXPECT_EQ(c.session->runtime().mode(), runtime::Mode::kIdle);
  std::vector<std::string> written;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) written.push_back(e.path().string());
  EXPECT_TRUE(written.empty()) << written.front();
  EXPECT_FALSE(fs::exists("/tmp/vtr-console-abs.vtrmap"));
  EXPECT_FALSE(fs::exists(root / "x.vtrmap"));
  fs::remove_all(root);
}

TEST(ConsoleApi, ATokenGuardsTheApiAndReadOnlyRefusesEveryCommand) {
  const fs::path maps = testing::testFolder("token");
  ConsoleOptions options;
  options.token = "s3cret-token";
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>(), options);
  EXPECT_EQ(c.get("/api/state").status, 401);
  EXPECT_EQ(c.get("/api/state", "wrong").status, 401);
  EXPECT_EQ(c.get("/api/state?token=wrong").status, 401);
  expectRefused(c.post(cmd("teach", {{"route", "r"}})), 401, "unauthorized");
  EXPECT_EQ(c.get("/api/stream").status, 401);
  EXPECT_EQ(c.get("/api/state", "s3cret-token").status, 200);
  EXPECT_EQ(c.get("/api/state?token=s3cret-token").status, 200);
  auto plain = c.client();
  const auto page = plain.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200) << "the page itself needs no token";
  EXPECT_NE(page->body.find("vtr console"), std::string::npos);
  expectAccepted(c.post(cmd("teach", {{"route", "r"}}), "s3cret-token"));
  EXPECT_THROW(ConsoleServer(c.server->api().context(), {},
                             [] {
                               ConsoleOptions open;
                               open.bind = "0.0.0.0";
                               return open;
                             }()),
               std::invalid_argument)
      << "another address needs a token";
  fs::remove_all(maps);

  const fs::path watch = testing::testFolder("readonly");
  ConsoleOptions ro;
  ro.read_only = true;
  ConsoleHarness r(watch, std::make_shared<runtime::testing::FakeFactory>(), ro);
  for (const std::string& name :
       std::vector<std::string>{"teach", "end_teach", "cancel_teach", "repeat", "pause", "resume",
                                "stop", "turn_back", "reset", "changes", "teleop"})
    expectRefused(r.post(cmd(name, {{"route", "r"}})), 403, "read_only");
  EXPECT_EQ(r.get("/api/state").body["console"]["read_only"], true);
  EXPECT_EQ(r.session->runtime().mode(), runtime::Mode::kIdle);
  fs::remove_all(watch);
}

TEST(ConsoleApi, AMapThatDoesNotOpenIsRefusedMapUnusableAndListedWithItsError) {
  const fs::path maps = testing::testFolder("corrupt");
  std::ofstream(maps / "broken.vtrmap") << "not a map";
  ConsoleHarness c(maps, nullptr);  // the real pipelines: they open the store
  expectRefused(c.post(cmd("repeat", {{"route", "broken"}})), 409, "map_unusable");
  const Reply routes = c.get("/api/routes");
  ASSERT_EQ(routes.status, 200);
  ASSERT_EQ(routes.body["routes"].size(), 1u);
  EXPECT_EQ(routes.body["routes"][0]["name"], "broken");
  EXPECT_FALSE(routes.body["routes"][0].value("error", "").empty());
  EXPECT_EQ(c.get("/api/routes/broken").status, 200) << "listed, with its error";
  EXPECT_EQ(c.get("/api/state").body["mode"], "idle");
  fs::remove_all(maps);
}

TEST(ConsoleApi, ASecondConsoleOnATakenPortFailsToStartWithTheAddress) {
  const fs::path maps = testing::testFolder("port");
  ConsoleHarness c(maps, std::make_shared<runtime::testing::FakeFactory>());
  ConsoleOptions same;
  same.port = c.port;
  ConsoleServer second(c.server->api().context(), {}, same);
  try {
    second.start();
    FAIL() << "two consoles on port " << c.port;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(c.port)), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(c.get("/api/state").status, 200) << "the first one serves on";
  fs::remove_all(maps);
}

}  // namespace
}  // namespace vtr::console
