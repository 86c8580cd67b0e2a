// The rlbridge ui protocol (tools/ui/API.md) without a browser: an in-process UiServer on an
// ephemeral port with a real ExperimentManager, driven by a Beast client (ui_client.h); and the
// real `rlbridge ui` binary once, for its listening line.
#include <array>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/socket.h>
#include <sys/time.h>

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <gtest/gtest.h>

#include "core/experiment_runner.h"
#include "core/registry.h"
#include "core/runs/run_manifest.h"
#include "tests/net/support/child_process.h"
#include "tests/ui/ui_client.h"
#include "tools/ui/access_token.h"
#include "tools/ui/embedded_assets.h"
#include "tools/ui/experiment_api.h"
#include "tools/ui/experiment_manager.h"
#include "tools/ui/frame_renderer.h"
#include "tools/ui/ui_server.h"

namespace rlbridge::ui {
namespace {

using nlohmann::json;
using testing::Get;
using testing::Http;
using testing::Post;
using testing::WebSocket;

// Frames without a presenter: a counter in an SVG, so the test sees frames flow and change.
FrameRendererFactory CountingRenderers() {
  return [] {
    auto count = std::make_shared<int>(0);
    return FrameRenderer([count](const ExperimentRunner&, bool presentation) -> std::optional<std::string> {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\"><text>" + std::string(presentation ? "presenting " : "") +
           std::to_string(++*count) + "</text></svg>";
    });
  };
}

std::filesystem::path FreshFolder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("rlbridge-ui-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  return folder;
}

// The server on its own thread, stopped and joined when the test ends.
class UiFixture : public ::testing::Test {
 protected:
  void StartServer(ServerOptions options = {}, ManagerLimits limits = {}) {
    out_ = FreshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    manager_ = std::make_unique<ExperimentManager>(out_, false, limits, renderers_);
    api_ = std::make_unique<ExperimentApi>(*manager_, HasPresenter);
    options.port = 0;
    server_ = std::make_unique<UiServer>(options, *api_);
    port_ = server_->port();
    thread_ = std::thread([this] { server_->Run(); });
  }

  void TearDown() override {
    if (server_) server_->Stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
    api_.reset();
    manager_.reset();
    std::filesystem::remove_all(out_);
  }

  // A grid experiment that runs until stopped.
  std::string StartEndlessGrid() {
    const auto reply = Post(port_, "/api/experiments",
                            R"({"agent":"q-learning","environment":"grid","seed":3,)"
                            R"("parameters":{"experiment.episodes":"0","experiment.steps_per_episode":"50"}})");
    EXPECT_EQ(reply.status, 201u) << reply.body;
    return reply.Json().value("id", "");
  }

  std::int64_t TotalSteps(const std::string& id) {
    for (const json& experiment : Get(port_, "/api/experiments").Json())
      if (experiment["id"] == id) return experiment["total_steps"];
    return -1;
  }

  FrameRendererFactory renderers_ = CountingRenderers();
  std::filesystem::path out_;
  std::unique_ptr<ExperimentManager> manager_;
  std::unique_ptr<ExperimentApi> api_;
  std::unique_ptr<UiServer> server_;
  std::thread thread_;
  std::uint16_t port_ = 0;
};

TEST_F(UiFixture, ComponentsListEveryRegisteredComponentWithItsProblemTypeAndParameters) {
  StartServer();
  const auto reply = Get(port_, "/api/components");
  ASSERT_EQ(reply.status, 200u) << reply.body;
  const json components = reply.Json();
  std::multiset<std::string> listed, registered;
  for (const json& agent : components["agents"]) listed.insert("agent " + agent["name"].get<std::string>() + " " + agent["problem_type"].get<std::string>());
  for (const json& env : components["environments"]) listed.insert("env " + env["name"].get<std::string>() + " " + env["problem_type"].get<std::string>());
  for (const auto& info : Registry::Instance().Agents()) registered.insert("agent " + info.name + " " + info.problem_type.FlagName());
  for (const auto& info : Registry::Instance().Environments()) registered.insert("env " + info.name + " " + info.problem_type.FlagName());
  EXPECT_EQ(listed, registered);

  const auto q_learning = std::find_if(components["agents"].begin(), components["agents"].end(),
                                       [](const json& a) { return a["name"] == "q-learning"; });
  ASSERT_NE(q_learning, components["agents"].end());
  const auto epsilon = std::find_if((*q_learning)["parameters"].begin(), (*q_learning)["parameters"].end(),
                                    [](const json& p) { return p["name"] == "epsilon"; });
  ASSERT_NE(epsilon, (*q_learning)["parameters"].end());
  EXPECT_EQ((*epsilon)["type"], "double");
  EXPECT_TRUE((*epsilon)["min"].is_number());
  EXPECT_TRUE((*epsilon)["max"].is_number());
  bool has_episodes = false;
  for (const json& p : components["experiment"]["parameters"]) has_episodes |= p["name"] == "experiment.episodes";
  EXPECT_TRUE(has_episodes);
}

TEST_F(UiFixture, FitsListsTheAgentsOfTheEnvironmentsProblemTypeAndRefusesUnknownOnes) {
  StartServer();
  const auto reply = Get(port_, "/api/fits?environment=grid");
  ASSERT_EQ(reply.status, 200u) << reply.body;
  const json answer = reply.Json();
  std::set<std::string> fits;
  for (const json& name : answer["agents"]) fits.insert(name);
  std::set<std::string> expected;
  for (const auto& env : Registry::Instance().Find(ComponentKind::kEnvironment, "grid"))
    for (const auto& agent : Registry::Instance().Agents(env.problem_type)) expected.insert(agent.name);
  EXPECT_EQ(fits, expected);
  EXPECT_TRUE(fits.contains("q-learning"));

  const auto unknown = Get(port_, "/api/fits?environment=gird");
  EXPECT_EQ(unknown.status, 404u);
  EXPECT_NE(unknown.Json()["error"].get<std::string>().find("gird"), std::string::npos);
}

TEST_F(UiFixture, ServesEveryEmbeddedAssetWithItsContentType) {
  StartServer();
  for (const EmbeddedAsset& asset : EmbeddedAssets()) {
    auto reply = Get(port_, std::string("/") + asset.name);
    EXPECT_EQ(reply.status, 200u) << asset.name;
    EXPECT_EQ(reply.body, asset.Text()) << asset.name;
    EXPECT_EQ(reply.headers["content-type"], ContentTypeFor(asset.name)) << asset.name;
  }
  auto index = Get(port_, "/");
  EXPECT_EQ(index.status, FindAsset("index.html") ? 200u : 404u);
  EXPECT_EQ(Get(port_, "/no-such-file.js").status, 404u);
  auto head = Http(port_, "HEAD", "/api/components");
  EXPECT_EQ(head.status, 200u);
  EXPECT_TRUE(head.body.empty());
  EXPECT_EQ(head.headers["content-length"], std::to_string(Get(port_, "/api/components").body.size()));
  EXPECT_EQ(Get(port_, "/../CMakeLists.txt").status, 404u);
}

TEST_F(UiFixture, RunningExperimentStreamsStatsCurveAndFramesToASubscriber) {
  StartServer();
  WebSocket ws(port_);
  const auto greeting = ws.ReadUntil([](const json& m) { return m["type"] == "experiments"; });
  ASSERT_TRUE(greeting);
  const std::string id = StartEndlessGrid();
  ws.Send(json{{"type", "subscribe"}, {"id", id}}.dump());

  std::optional<json> stats, first_curve, frame;
  while (!stats || !first_curve || !frame) {
    const auto message = ws.ReadUntil([&](const json& m) { return m.value("id", "") == id; });
    ASSERT_TRUE(message) << "stats " << bool(stats) << ", curve " << bool(first_curve) << ", frame " << bool(frame);
    if ((*message)["type"] == "stats" && (*message)["steps_per_second"] > 0) stats = message;
    if ((*message)["type"] == "curve" && !first_curve) first_curve = message;
    if ((*message)["type"] == "frame") frame = message;
  }
  EXPECT_EQ((*stats)["status"], "running");
  EXPECT_GT((*stats)["total_steps"], 0);
  // The whole curve so far in bins [first, last, mean, min, max], consecutive from episode 1.
  const json& bins = (*first_curve)["bins"];
  ASSERT_FALSE(bins.empty());
  EXPECT_LE(bins.size(), ManagerLimits{}.max_curve_bins);
  EXPECT_EQ(bins[0][0], 1);
  for (std::size_t i = 1; i < bins.size(); ++i) ASSERT_EQ(bins[i][0], bins[i - 1][1].get<int>() + 1);
  EXPECT_TRUE(bins[0][2].is_number());
  EXPECT_TRUE((*frame)["svg"].get<std::string>().starts_with("<svg"));
}

// The bins of episodes.csv's returns computed here by plain chunking: k episodes per bin.
std::vector<std::array<double, 5>> ChunkedReport(const std::filesystem::path& csv, std::int64_t k) {
  std::ifstream file(csv);
  std::string line;
  std::getline(file, line);  // episode,episode_length,episode_return
  std::vector<std::array<double, 5>> bins;
  std::int64_t count = 0;
  double sum = 0;
  while (std::getline(file, line)) {
    const double episode = std::stod(line.substr(0, line.find(',')));
    const double value = std::stod(line.substr(line.rfind(',') + 1));
    if (count % k == 0) bins.push_back({episode, episode, 0, value, value});
    auto& bin = bins.back();
    sum = (count % k == 0 ? 0 : sum) + value;
    ++count;
    const std::int64_t in_bin = (count - 1) % k + 1;
    bin = {bin[0], episode, sum / static_cast<double>(in_bin), std::min(bin[3], value), std::max(bin[4], value)};
  }
  return bins;
}

TEST_F(UiFixture, AFastRunsCurveBinsEveryEpisodeAndALateClientGetsAllOfIt) {
  StartServer();
  const auto reply = Post(port_, "/api/experiments",
                          R"({"agent":"q-learning","environment":"grid","seed":5,"parameters":{"experiment.episodes":"20000"}})");
  ASSERT_EQ(reply.status, 201u) << reply.body;
  const std::string id = reply.Json()["id"];
  WebSocket first(port_);
  // The run ends in about a second; the "experiments" message (greeting or broadcast) says when.
  ASSERT_TRUE(first.ReadUntil([&](const json& m) {
    if (m["type"] != "experiments") return false;
    for (const json& e : m["experiments"])
      if (e["id"] == id) return e["status"] == "completed";
    return false;
  }));
  WebSocket late(port_);  // connects after the end: the greeting carries the whole curve
  const auto curve = late.ReadUntil([&](const json& m) { return m["type"] == "curve" && m["id"] == id; });
  ASSERT_TRUE(curve);
  const std::int64_t episodes = (*curve)["episodes"], k = (*curve)["episodes_per_bin"];
  const auto expected = ChunkedReport(out_ / id / "episodes.csv", k);
  const json& bins = (*curve)["bins"];
  ASSERT_EQ(bins.size(), expected.size());
  EXPECT_LE(bins.size(), ManagerLimits{}.max_curve_bins);
  EXPECT_EQ(bins.back()[1], episodes);
  for (std::size_t j = 0; j < bins.size(); ++j)
    for (std::size_t c = 0; c < 5; ++c) ASSERT_NEAR(bins[j][c].get<double>(), expected[j][c], 1e-9) << "bin " << j << " column " << c;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST_F(UiFixture, TheRunRecordNamesTheRandomSeedAndItsRerunRepeatsTheReportByteForByte) {
  StartServer();
  WebSocket ws(port_);
  const auto reply = Post(port_, "/api/experiments",
                          R"({"agent":"q-learning","environment":"grid",)"
                          R"("parameters":{"experiment.episodes":"300","agent.beta":"0.2"}})");
  ASSERT_EQ(reply.status, 201u) << reply.body;
  const std::string id = reply.Json()["id"];
  ASSERT_TRUE(ws.ReadUntil([&](const json& m) {
    if (m["type"] != "experiments") return false;
    for (const json& e : m["experiments"])
      if (e["id"] == id) return e["status"] == "completed";
    return false;
  }));
  json listed;
  for (const json& e : Get(port_, "/api/experiments").Json())
    if (e["id"] == id) listed = e;
  const auto manifest = ReadManifest(out_ / id);
  ASSERT_TRUE(manifest);
  EXPECT_EQ(manifest->status, "complete");
  EXPECT_EQ(manifest->agent, "q-learning");
  EXPECT_EQ(manifest->environment, "grid");
  EXPECT_EQ(manifest->parameters, (SweepParameters{{"agent.beta", "0.2"}, {"experiment.episodes", "300"}}));
  EXPECT_EQ(listed["seed"], std::to_string(manifest->seed));
  EXPECT_LT(manifest->seed, std::uint64_t{1} << 53);
  EXPECT_FALSE(manifest->start.empty());
  EXPECT_FALSE(manifest->end.empty());
  EXPECT_TRUE(manifest->changes.empty());
  ASSERT_EQ(listed["rerun"], manifest->rerun);
  ASSERT_TRUE(manifest->rerun.starts_with("rlbridge run ")) << manifest->rerun;

  // The copied command, run by a shell as a user would, with this build's rlbridge.
  rlbridge::testing::ChildProcess rerun({"/bin/sh", "-c", RLBRIDGE_BINARY + manifest->rerun.substr(8)});
  const auto status = rerun.WaitForExit(std::chrono::seconds(60));
  ASSERT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << manifest->rerun;
  const std::string original = ReadFile(out_ / id / "episodes.csv");
  EXPECT_GT(std::count(original.begin(), original.end(), '\n'), 300);
  EXPECT_EQ(ReadFile(out_ / id / "rerun" / "episodes.csv"), original) << manifest->rerun;
}

TEST_F(UiFixture, TheRunRecordListsEveryChangeAndPresentationToggleWithItsStepAndEpisode) {
  StartServer();
  const std::string id = StartEndlessGrid();
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.epsilon","value":"0.05"})").status, 200u);
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/present", R"({"on":true})").status, 200u);
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/present", R"({"on":false})").status, 200u);
  // A refused change is not a change.
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.epsilon","value":"7"})").status, 400u);
  const auto running = ReadManifest(out_ / id);
  ASSERT_TRUE(running);
  EXPECT_EQ(running->status, "running");
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/stop", "").Json()["ended"], true);
  const auto manifest = ReadManifest(out_ / id);
  ASSERT_TRUE(manifest);
  EXPECT_EQ(manifest->status, "stopped");
  EXPECT_EQ(manifest->seed, 3u);
  ASSERT_EQ(manifest->changes.size(), 3u);
  EXPECT_EQ(manifest->changes[0].path, "agent.epsilon");
  EXPECT_EQ(manifest->changes[0].value, "0.05");
  EXPECT_EQ(manifest->changes[1].path, "experiment.presentation_steps");
  EXPECT_EQ(manifest->changes[1].value, "1");
  EXPECT_EQ(manifest->changes[2].value, "0");
  for (std::size_t i = 1; i < manifest->changes.size(); ++i) {
    EXPECT_GE(manifest->changes[i].step, manifest->changes[i - 1].step);
    EXPECT_GE(manifest->changes[i].episode, manifest->changes[i - 1].episode);
  }
  EXPECT_FALSE(manifest->changes[0].time.empty());
}

TEST_F(UiFixture, FramesAreRenderedOnlyForSubscribedClients) {
  StartServer();
  WebSocket watcher(port_), bystander(port_);
  const std::string id = StartEndlessGrid();
  watcher.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  ASSERT_TRUE(watcher.ReadUntil([&](const json& m) { return m["type"] == "frame"; }));
  // The bystander gets stats of the same experiment, but never a frame.
  int stats_seen = 0;
  while (stats_seen < 3) {
    const auto message = bystander.ReadUntil([](const json& m) { return m["type"] == "stats" || m["type"] == "frame"; });
    ASSERT_TRUE(message);
    ASSERT_NE((*message)["type"], "frame");
    ++stats_seen;
  }
}

TEST_F(UiFixture, ParameterChangesAreAppliedOrRefusedWithTheCliMessage) {
  StartServer();
  const std::string id = StartEndlessGrid();
  const auto valid = Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.epsilon","value":"0.05"})");
  EXPECT_EQ(valid.status, 200u) << valid.body;

  // What `rlbridge run --agent.alpah 0.1` and a live change say (after "rlbridge run: ").
  std::string expected_typo, expected_bound;
  auto experiment = MakeExperiment("q-learning", "grid");
  try {
    experiment->RequestParameterChange("agent.alpah", "0.1");
  } catch (const ParameterError& e) {
    expected_typo = e.what();
  }
  try {
    experiment->RequestParameterChange("agent.epsilon", "7");
  } catch (const ParameterError& e) {
    expected_bound = e.what();
  }
  ASSERT_FALSE(expected_typo.empty());
  ASSERT_FALSE(expected_bound.empty());
  const auto typo = Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.alpah","value":"0.1"})");
  EXPECT_EQ(typo.status, 400u);
  EXPECT_EQ(typo.Json()["error"], expected_typo);
  const auto bound = Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.epsilon","value":"7"})");
  EXPECT_EQ(bound.status, 400u);
  EXPECT_EQ(bound.Json()["error"], expected_bound);

  // A bad parameter at start is refused with the message `rlbridge run` prints.
  std::string expected_start;
  try {
    MakeExperiment("q-learning", "grid", {.parameters = {{"agent.alpah", "0.1"}}});
  } catch (const std::invalid_argument& e) {
    expected_start = e.what();
  }
  const auto start = Post(port_, "/api/experiments", R"({"agent":"q-learning","environment":"grid","parameters":{"agent.alpah":"0.1"}})");
  EXPECT_EQ(start.status, 400u);
  EXPECT_EQ(start.Json()["error"], expected_start);
}

TEST_F(UiFixture, PresentSwitchesThePresentationStepsAndTheFrames) {
  StartServer();
  const std::string id = StartEndlessGrid();
  WebSocket ws(port_);
  ws.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/present", R"({"on":true})").status, 200u);
  const auto frame = ws.ReadUntil([&](const json& m) {
    return m["type"] == "frame" && m["svg"].get<std::string>().find("presenting") != std::string::npos;
  });
  EXPECT_TRUE(frame);
  bool presenting = false;
  for (const json& e : Get(port_, "/api/experiments").Json()) presenting |= e["id"] == id && e["presenting"] == true;
  EXPECT_TRUE(presenting);
  EXPECT_EQ(Post(port_, "/api/experiments/" + id + "/present", R"({"on":"yes"})").status, 400u);
}

TEST_F(UiFixture, StopKeepsTheReportWholeAndDownloadable) {
  StartServer();
  const std::string id = StartEndlessGrid();
  WebSocket ws(port_);
  ASSERT_TRUE(ws.ReadUntil([&](const json& m) { return m["type"] == "curve" && m["bins"].size() > 0; }));
  const auto stopped = Post(port_, "/api/experiments/" + id + "/stop", "");
  ASSERT_EQ(stopped.status, 200u);
  EXPECT_EQ(stopped.Json()["ended"], true);
  const auto list = Get(port_, "/api/experiments").Json();
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["status"], "stopped");

  auto report = Get(port_, "/api/experiments/" + id + "/report.csv");
  ASSERT_EQ(report.status, 200u);
  EXPECT_EQ(report.headers["content-type"], "text/csv; charset=utf-8");
  std::ifstream file(out_ / id / "episodes.csv");
  const std::string on_disk((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(report.body, on_disk);
  std::istringstream lines(report.body);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "episode,episode_length,episode_return");
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
    EXPECT_EQ(line.rfind(std::to_string(rows) + ",", 0), 0u) << line;
  }
  EXPECT_GT(rows, 0);
  EXPECT_EQ(Post(port_, "/api/experiments/" + id + "/parameters", R"({"path":"agent.epsilon","value":"0.1"})").status, 409u);
  EXPECT_EQ(Post(port_, "/api/experiments/" + id + "/stop", "{}").status, 200u);  // again: no-op
}

TEST_F(UiFixture, PlotIsTheLearningCurveOfTheReportSoFar) {
  StartServer();
  const std::string id = StartEndlessGrid();
  WebSocket ws(port_);
  ASSERT_TRUE(ws.ReadUntil([&](const json& m) { return m["type"] == "curve" && m["episodes"] > 1; }));
  // Reports reach the file once a second (buffered): until the first rows have, the plot is a 409
  // that says so; ask again until they are there, for at most 10 s.
  auto plot = Get(port_, "/api/experiments/" + id + "/plot.svg");
  for (const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
       plot.status == 409u && std::chrono::steady_clock::now() < give_up;)
    plot = Get(port_, "/api/experiments/" + id + "/plot.svg");
  ASSERT_EQ(plot.status, 200u) << plot.body;
  EXPECT_EQ(plot.headers["content-type"], "image/svg+xml");
  EXPECT_NE(plot.body.find("<svg"), std::string::npos);
  EXPECT_NE(plot.body.find("q-learning on grid (" + id + ")"), std::string::npos);  // the legend
  EXPECT_EQ(Get(port_, "/api/experiments/e9/plot.svg").status, 404u);
}

TEST_F(UiFixture, FramesAreTheEnvironmentsPresenterDrawing) {
  renderers_ = PresenterFrameRenderers();
  StartServer();
  const auto components = Get(port_, "/api/components").Json();
  bool grid_has_presenter = false;
  for (const json& env : components["environments"]) grid_has_presenter |= env["name"] == "grid" && env["presenter"] == true;
  EXPECT_TRUE(grid_has_presenter);
  const std::string id = StartEndlessGrid();
  WebSocket ws(port_);
  ws.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  const auto frame = ws.ReadUntil([&](const json& m) { return m["type"] == "frame"; });
  ASSERT_TRUE(frame);
  const std::string svg = (*frame)["svg"];
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"400"), std::string::npos) << svg.substr(0, 300);
}

TEST_F(UiFixture, BadJsonWrongTypesUnknownFieldsAndUnknownIdsAreRefusedClearly) {
  StartServer();
  const auto expect_error = [&](const std::string& target, const std::string& body, unsigned status, const std::string& says) {
    const auto reply = Post(port_, target, body);
    EXPECT_EQ(reply.status, status) << body << " -> " << reply.body;
    const json error = reply.Json();
    ASSERT_TRUE(error.is_object()) << reply.body;
    EXPECT_NE(error.value("error", "").find(says), std::string::npos) << reply.body;
  };
  expect_error("/api/experiments", "{not json", 400, "not valid JSON");
  expect_error("/api/experiments", "[1,2]", 400, "must be a JSON object");
  expect_error("/api/experiments", R"({"agent":1,"environment":"grid"})", 400, "'agent' must be a string");
  expect_error("/api/experiments", R"({"environment":"grid"})", 400, "'agent' is required");
  expect_error("/api/experiments", R"({"agent":"q-learning","environment":"grid","colour":"red"})", 400,
               "unknown field 'colour'");
  expect_error("/api/experiments", R"({"agent":"q-learning","environment":"grid","seed":-1})", 400, "'seed'");
  expect_error("/api/experiments", R"({"agent":"q-learning","environment":"grid","seed":1.5})", 400, "'seed'");
  expect_error("/api/experiments", R"({"agent":"q-learning","environment":"grid","parameters":[]})", 400, "'parameters'");
  expect_error("/api/experiments", R"({"agent":"q-learning","environment":"grid","problem_type":"int-float"})", 400, "int-int");
  expect_error("/api/experiments", R"({"agent":"nope","environment":"grid"})", 400, "nope");
  expect_error("/api/experiments/e9/stop", "{}", 404, "no experiment 'e9'");
  EXPECT_EQ(Get(port_, "/api/nothing").status, 404u);
  EXPECT_EQ(Http(port_, "DELETE", "/api/experiments").status, 405u);
  EXPECT_TRUE(Get(port_, "/api/experiments").Json().empty());  // nothing was started by the bad requests
}

TEST_F(UiFixture, HugeBodiesAndHeadersAreRefusedBeforeTheyAreRead) {
  StartServer();
  const auto body = Post(port_, "/api/experiments", std::string(200 * 1024, ' '));
  EXPECT_EQ(body.status, 413u);
  EXPECT_NE(body.Json()["error"].get<std::string>().find("65536"), std::string::npos);
  const auto header = Http(port_, "GET", "/api/components", "", {{"X-Padding", std::string(20 * 1024, 'x')}});
  EXPECT_EQ(header.status, 431u);
  EXPECT_EQ(Get(port_, "/api/experiments").status, 200u);  // still serving
}

TEST_F(UiFixture, BadWebSocketMessagesGetErrorsAndHugeOnesCloseTheConnection) {
  StartServer();
  WebSocket ws(port_);
  const auto error_for = [&](const std::string& text) {
    ws.Send(text);
    auto reply = ws.ReadUntil([](const json& m) { return m["type"] == "error"; });
    return reply ? (*reply)["message"].get<std::string>() : std::string("(no error message)");
  };
  EXPECT_NE(error_for("{nope").find("not a JSON object"), std::string::npos);
  EXPECT_NE(error_for(R"({"type":"dance"})").find("unknown message type 'dance'"), std::string::npos);
  EXPECT_NE(error_for(R"({"type":"subscribe","id":"e1","x":1})").find("unknown field 'x'"), std::string::npos);
  EXPECT_NE(error_for(R"({"type":"subscribe","id":7})").find("'id' must be a string"), std::string::npos);
  EXPECT_NE(error_for(R"({"type":"subscribe","id":"e42"})").find("no experiment 'e42'"), std::string::npos);

  // Just over the 16 KiB limit, so the whole message is sent before the server answers.
  ws.TrySend(std::string(17 * 1024, 'x'));
  while (ws.Read()) {
  }
  EXPECT_EQ(ws.close_code(), 1009);
  EXPECT_EQ(ws.close_reason(), "message too big: at most 16384 bytes");
  WebSocket huge(port_);
  huge.TrySend(std::string(4 << 20, 'x'));  // the server may close while this is still being sent
  while (huge.Read()) {
  }
  EXPECT_EQ(Get(port_, "/api/experiments").status, 200u);
}

TEST_F(UiFixture, FiftyClientsComingAndGoingNeverStopTheExperimentOrTheServer) {
  StartServer();
  const std::string id = StartEndlessGrid();
  std::vector<std::thread> clients;
  std::atomic<int> greeted{0};
  for (int i = 0; i < 50; ++i)
    clients.emplace_back([&, i] {
      WebSocket ws(port_);
      if (i % 2 == 0) ws.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
      if (ws.ReadUntil([](const json& m) { return m["type"] == "experiments"; })) ++greeted;
      // Odd clients leave without reading the rest: the server must drop, not wait.
    });
  for (auto& client : clients) client.join();
  EXPECT_EQ(greeted.load(), 50);
  const std::int64_t before = TotalSteps(id);
  WebSocket ws(port_);
  const auto later = ws.ReadUntil([&](const json& m) { return m["type"] == "stats" && m["total_steps"] > before; });
  ASSERT_TRUE(later) << "the experiment stopped advancing after the clients left";
  EXPECT_EQ((*later)["status"], "running");
}

TEST_F(UiFixture, ASlowClientLosesFramesButNeverStallsTheExperimentOrOthers) {
  ServerOptions options;
  options.limits.max_queued_messages = 4;
  StartServer(options);
  const std::string id = StartEndlessGrid();
  WebSocket slow(port_);  // subscribes and never reads again
  slow.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  WebSocket reader(port_);
  reader.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  std::int64_t last = 0;
  for (int i = 0; i < 10; ++i) {
    const auto stats = reader.ReadUntil([&](const json& m) { return m["type"] == "stats" && m["total_steps"] > last; });
    ASSERT_TRUE(stats) << "stats stopped after " << i << " updates";
    last = (*stats)["total_steps"];
  }
  ASSERT_TRUE(reader.ReadUntil([&](const json& m) { return m["type"] == "frame"; }));
}

TEST_F(UiFixture, WebSocketsCannotTakeTheSlotsThePageAndTheApiNeed) {
  ServerOptions options;
  options.limits.max_connections = 4;
  options.limits.max_websockets = 2;
  StartServer(options);
  WebSocket first(port_), second(port_);
  ASSERT_TRUE(second.ReadUntil([](const json& m) { return m["type"] == "experiments"; }));
  EXPECT_ANY_THROW(WebSocket{port_});  // answered 503 "too many live pages"
  const auto page = Get(port_, "/");
  EXPECT_NE(page.status, 503u);
  EXPECT_EQ(Get(port_, "/api/experiments").status, 200u);
}

TEST_F(UiFixture, ConnectionsThatSendNothingAreClosedSoTheyCannotLockThePageOut) {
  ServerOptions options;
  options.limits.max_connections = 3;
  StartServer(options);
  boost::asio::io_context io;
  std::vector<boost::asio::ip::tcp::socket> idle;
  for (int i = 0; i < 3; ++i) {
    idle.emplace_back(io).connect({boost::asio::ip::make_address("127.0.0.1"), port_});
    // Bounded: a server that never closed it fails the test after 20 s instead of hanging.
    const timeval wait{20, 0};
    ::setsockopt(idle.back().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  }
  for (auto& socket : idle) {
    char byte = 0;
    boost::system::error_code error;
    socket.read_some(boost::asio::buffer(&byte, 1), error);
    EXPECT_EQ(error, boost::asio::error::eof) << error.message();  // closed by the server, not timed out here
  }
  // Closed on the server's side: the page gets in again.
  unsigned status = 503;
  for (int attempt = 0; attempt < 1000 && status == 503; ++attempt) status = Get(port_, "/api/experiments").status;
  EXPECT_EQ(status, 200u);
}

TEST_F(UiFixture, ConnectionsOverTheLimitAreAnsweredAt503AndTheServerRecovers) {
  ServerOptions options;
  options.limits.max_connections = 3;
  StartServer(options);
  std::vector<std::unique_ptr<WebSocket>> open;
  for (int i = 0; i < 3; ++i) open.push_back(std::make_unique<WebSocket>(port_));
  for (auto& ws : open) ASSERT_TRUE(ws->ReadUntil([](const json& m) { return m["type"] == "experiments"; }));
  const auto refused = Get(port_, "/api/experiments");
  EXPECT_EQ(refused.status, 503u);
  EXPECT_NE(refused.Json()["error"].get<std::string>().find("limit 3"), std::string::npos);
  open.pop_back();
  // The server notices the close on its own thread; the next requests get through once it has.
  unsigned status = 503;
  for (int attempt = 0; attempt < 1000 && status == 503; ++attempt) status = Get(port_, "/api/experiments").status;
  EXPECT_EQ(status, 200u);
}

TEST_F(UiFixture, ExperimentLimitIsEnforcedWithAClearError) {
  ManagerLimits limits;
  limits.max_experiments = 2;
  limits.max_running = 1;
  StartServer({}, limits);
  StartEndlessGrid();
  const auto second = Post(port_, "/api/experiments", R"({"agent":"q-learning","environment":"grid"})");
  EXPECT_EQ(second.status, 409u);
  EXPECT_NE(second.Json()["error"].get<std::string>().find("limit 1"), std::string::npos);
}

TEST_F(UiFixture, AFinishedExperimentCanBeClosedItsFilesStayAndItsSlotIsFreeAgain) {
  ManagerLimits limits;
  limits.max_experiments = 1;
  StartServer({}, limits);
  const std::string id = StartEndlessGrid();
  const auto running = Post(port_, "/api/experiments/" + id + "/close", "");
  EXPECT_EQ(running.status, 409u);
  EXPECT_NE(running.Json()["error"].get<std::string>().find("stop it before closing"), std::string::npos);
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/stop", "").Json()["ended"], true);
  const auto full = Post(port_, "/api/experiments", R"({"agent":"q-learning","environment":"grid"})");
  EXPECT_EQ(full.status, 409u);
  EXPECT_NE(full.Json()["error"].get<std::string>().find("close a finished one"), std::string::npos);
  ASSERT_EQ(Post(port_, "/api/experiments/" + id + "/close", "{}").status, 200u);
  EXPECT_TRUE(Get(port_, "/api/experiments").Json().empty());
  EXPECT_TRUE(std::filesystem::exists(out_ / id / "episodes.csv"));
  EXPECT_TRUE(std::filesystem::exists(out_ / id / "manifest.json"));
  EXPECT_EQ(Post(port_, "/api/experiments/" + id + "/close", "").status, 404u);
  const auto next = Post(port_, "/api/experiments", R"({"agent":"q-learning","environment":"grid"})");
  ASSERT_EQ(next.status, 201u) << next.body;
  EXPECT_NE(next.Json()["id"], id);
}

TEST_F(UiFixture, AFinishedRunKeepsItsLastFrameForAClientThatSubscribesLater) {
  StartServer();
  WebSocket first(port_);
  const auto reply = Post(port_, "/api/experiments",
                          R"({"agent":"q-learning","environment":"grid","seed":2,"parameters":{"experiment.episodes":"20"}})");
  ASSERT_EQ(reply.status, 201u) << reply.body;
  const std::string id = reply.Json()["id"];
  ASSERT_TRUE(first.ReadUntil([&](const json& m) {
    if (m["type"] != "experiments") return false;
    for (const json& e : m["experiments"])
      if (e["id"] == id) return e["status"] == "completed";
    return false;
  }));
  WebSocket later(port_);
  later.Send(json{{"type", "subscribe"}, {"id", id}}.dump());
  const auto frame = later.ReadUntil([&](const json& m) { return m["type"] == "frame" && m["id"] == id; });
  ASSERT_TRUE(frame);
  EXPECT_TRUE((*frame)["svg"].get<std::string>().starts_with("<svg"));
}

TEST(UiRestart, AServerRestartedOnTheSameFolderStartsAfterTheIdsAlreadyThere) {
  const auto out = FreshFolder("restart");
  const StartRequest grid{.agent = "q-learning", .environment = "grid", .problem_type = std::nullopt, .seed = 1,
                          .parameters = {{"experiment.episodes", "5"}}};
  for (const std::string expected : {"e1", "e2"}) {
    ExperimentManager first(out, false);
    EXPECT_EQ(first.Start(grid), expected);
  }
  std::filesystem::create_directories(out / "e9");       // an earlier server's folder, however it ended
  std::filesystem::create_directories(out / "e10-old");  // not an id
  ExperimentManager restarted(out, false);
  EXPECT_EQ(restarted.Start(grid), "e10");
  EXPECT_EQ(restarted.Start(grid), "e11");
  std::filesystem::remove_all(out);
}

TEST_F(UiFixture, ForeignOriginsAndForeignHostNamesAreRefused) {
  StartServer();
  const auto cross_site = Http(port_, "POST", "/api/experiments", R"({"agent":"q-learning","environment":"grid"})",
                               {{"Origin", "http://evil.example"}, {"Content-Type", "application/json"}});
  EXPECT_EQ(cross_site.status, 403u);
  const auto rebound = Http(port_, "GET", "/api/experiments", "", {{"Host", "evil.example:" + std::to_string(port_)}});
  EXPECT_EQ(rebound.status, 403u);
  const auto same_site = Http(port_, "GET", "/api/experiments", "",
                              {{"Origin", "http://127.0.0.1:" + std::to_string(port_)}});
  EXPECT_EQ(same_site.status, 200u);
  EXPECT_TRUE(Get(port_, "/api/experiments").Json().empty());
}

// The Origin must be this server exactly: a site whose name only starts with ours (a DNS name
// anyone can register under their own domain) is another site.
TEST_F(UiFixture, AnOriginThatOnlyStartsWithOurAddressIsRefused) {
  StartServer();
  const std::string ours = "http://127.0.0.1:" + std::to_string(port_);
  for (const std::string& origin : {ours + ".evil.example", ours + "0", ours + "/", std::string("http://127.0.0.1")}) {
    const auto response = Http(port_, "POST", "/api/experiments", R"({"agent":"q-learning","environment":"grid"})",
                               {{"Origin", origin}, {"Content-Type", "application/json"}});
    EXPECT_EQ(response.status, 403u) << "Origin " << origin;
  }
  EXPECT_TRUE(Get(port_, "/api/experiments").Json().empty()) << "a refused request started an experiment";
}

TEST_F(UiFixture, OffLoopbackEveryRequestAndTheWebSocketNeedTheToken) {
  ServerOptions options;
  options.host = "0.0.0.0";
  StartServer(options);
  const std::string url = server_->Url();
  const std::size_t at = url.find("?token=");
  ASSERT_NE(at, std::string::npos) << url;
  const std::string token = url.substr(at + 7);
  EXPECT_EQ(token.size(), 32u);

  EXPECT_EQ(Get(port_, "/api/components").status, 401u);
  EXPECT_EQ(Get(port_, "/api/components?token=" + std::string(32, '0')).status, 401u);
  auto with_query = Get(port_, "/api/experiments?token=" + token);
  EXPECT_EQ(with_query.status, 200u);
  const std::string cookie = with_query.headers["set-cookie"];
  EXPECT_NE(cookie.find("rlbridge_token=" + token), std::string::npos);
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_EQ(Http(port_, "GET", "/api/experiments", "", {{"Cookie", "rlbridge_token=" + token}}).status, 200u);
  EXPECT_EQ(Http(port_, "GET", "/api/experiments", "", {{"Authorization", "Bearer " + token}}).status, 200u);
  EXPECT_EQ(Http(port_, "GET", "/", "", {{"Authorization", "Bearer nope"}}).status, 401u);

  EXPECT_ANY_THROW(WebSocket(port_, "/ws"));
  WebSocket ws(port_, "/ws?token=" + token);
  EXPECT_TRUE(ws.ReadUntil([](const json& m) { return m["type"] == "experiments"; }));
}

TEST(AccessToken, ComparesWholeTokensOnly) {
  const std::string token = NewAccessToken();
  EXPECT_EQ(token.size(), 32u);
  EXPECT_NE(token, NewAccessToken());
  EXPECT_TRUE(TokensEqual(token, token));
  EXPECT_FALSE(TokensEqual(token.substr(0, 31), token));
  EXPECT_FALSE(TokensEqual(std::string(32, 'a'), token));
  EXPECT_TRUE(IsLoopbackHost("127.0.0.1"));
  EXPECT_TRUE(IsLoopbackHost("::1"));
  EXPECT_TRUE(IsLoopbackHost("localhost"));
  EXPECT_FALSE(IsLoopbackHost("0.0.0.0"));
  EXPECT_FALSE(IsLoopbackHost("192.168.1.2"));
}

TEST(UiBinary, PrintsItsListeningLineAndAnswers) {
  const auto out = FreshFolder("binary");
  rlbridge::testing::ChildProcess ui({RLBRIDGE_BINARY, "ui", "--port", "0", "--out", out.string()});
  const auto line = ui.WaitForLineStartingWith("rlbridge ui: listening on http://127.0.0.1:", std::chrono::seconds(30));
  ASSERT_TRUE(line) << "no listening line";
  const auto port = static_cast<std::uint16_t>(std::stoi(line->substr(0, line->find('/'))));
  EXPECT_EQ(Get(port, "/api/components").status, 200u);
  ui.Signal(SIGTERM);
  const auto status = ui.WaitForExit(std::chrono::seconds(30));
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << rlbridge::testing::DescribeWaitStatus(*status);
  std::filesystem::remove_all(out);
}

TEST(UiBinary, BoundToEveryAddressItPrintsAnAddressABrowserCanOpen) {
  const auto out = FreshFolder("wildcard");
  rlbridge::testing::ChildProcess ui({RLBRIDGE_BINARY, "ui", "--host", "0.0.0.0", "--port", "0", "--out", out.string()});
  const auto line = ui.WaitForLineStartingWith("rlbridge ui: listening on http://", std::chrono::seconds(30));
  ASSERT_TRUE(line) << "no listening line";
  EXPECT_EQ(line->find("0.0.0.0"), std::string::npos) << *line;
  EXPECT_NE(line->find("?token="), std::string::npos) << *line;  // beyond loopback: the token
  // The printed address answers (it is one of this machine's, or loopback when it has none).
  const std::string host = line->substr(0, line->find(':'));
  const auto port = static_cast<std::uint16_t>(std::stoi(line->substr(host.size() + 1)));
  const std::string token = line->substr(line->find("?token=") + 7);
  EXPECT_EQ(Get(port, "/api/components?token=" + token).status, 200u);
  ui.Signal(SIGTERM);
  EXPECT_TRUE(ui.WaitForExit(std::chrono::seconds(30)));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace rlbridge::ui
