// `rlbridge present`: trains an agent (or not), then plays episodes of its not-learning policy on the
// experiment's presentation copy of the environment and writes every state as a numbered PNG and
// SVG frame, plus summary.png, a grid of every k-th frame. The drawing is the environment's
// presenter (environments/presenters); the command only wires the experiment, the frames and files.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/experiment_runner.h"
#include "core/registry.h"
#include "core/tabular_values.h"
#include "core/reporting/report_spec.h"
#include "environments/presenters/presenter.h"
#include "environments/presenters/render.h"
#include "environments/presenters/world_view.h"
#include "tools/cli/command.h"
#include "tools/cli/output_folder.h"
#include "tools/cli/parameter_flags.h"
#include "tools/cli/plugins.h"
#include "tools/cli/stderr_log.h"
#include "tools/cli/stop_signals.h"

namespace rlbridge::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxFramesLimit = 100000;    // --max-frames may not ask for more
constexpr int kStatusBandPixels = 20;      // below the presenter's drawing, for the status line
constexpr int kMinSceneSide = 16;          // pixels
constexpr int kMaxThumbnails = 48;         // in summary.png
constexpr int kThumbnailWidth = 160;       // pixels
constexpr int kSummaryColumns = 8;
constexpr int kSummaryGapPixels = 4;
constexpr const char* kSummaryFile = "summary.png";

constexpr const char* kPresentFooter = R"(Trains --train-episodes episodes (0: the untrained agent; sets experiment.episodes), then plays
  --episodes episodes of the agent's not-learning policy on the experiment's presentation copy of the
  environment (its own random stream, as experiment.presentation_steps uses) and writes each state:
    DIR/frame-000001.png and DIR/frame-000001.svg, ...   the start state of each episode, then one per step
    DIR/summary.png                                      every k-th frame (--every K; default: chosen so
                                                         that at most 48 fit), left to right, top to bottom
  An episode ends at a terminal state or experiment.steps_per_episode (--max-steps). The same
  command with the same --seed writes the same files byte for byte.

Parameters: --agent.NAME VALUE, --env.NAME VALUE, --experiment.NAME VALUE (or NAME=VALUE), or
  --param PATH=VALUE, as for `rlbridge run`; `rlbridge list` says which environments have a presenter.

Output: --out DIR, or a fresh runs/ENV-AGENT-present-YYYYmmdd-HHMMSS/. Frames and summary.png that
  already exist are never replaced without --overwrite; with it, the old frames are removed first,
  so the folder holds exactly this presentation.
Exit codes: 0 done (also when --max-frames cut the presentation short, with a warning), 1 a
  component or a file failed, 2 bad input, 130/143 stopped by SIGINT/SIGTERM.)";

struct PresentFlags {
  std::string agent;
  std::string environment;
  int episodes = 1;
  int train_episodes = 0;
  std::uint64_t seed = 0;
  std::string size = "400x400";
  int every = 0;  // 0: automatic
  int max_frames = 2000;
  bool values = false;
  std::optional<int> max_steps;
  std::vector<std::string> parameters;
  std::string problem_type;
  OutputFlags output;
  std::vector<std::string> plugins;
};

struct CanvasSize {
  int width, height;
};

CanvasSize ParseSize(const std::string& text) {
  static const std::regex kPattern("([0-9]{1,5})x([0-9]{1,5})");
  std::smatch match;
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("--size " + text + ": " + why);
  };
  if (!std::regex_match(text, match, kPattern)) throw fail("expected WIDTHxHEIGHT in pixels, e.g. 400x400");
  const CanvasSize size{std::stoi(match[1]), std::stoi(match[2])};
  if (size.width < kMinSceneSide || size.width > kMaxCanvasSide || size.height < kMinSceneSide + kStatusBandPixels ||
      size.height > kMaxCanvasSide)
    throw fail("the width must be in [" + std::to_string(kMinSceneSide) + ", " + std::to_string(kMaxCanvasSide) +
               "] and the height in [" + std::to_string(kMinSceneSide + kStatusBandPixels) + ", " +
               std::to_string(kMaxCanvasSide) + "] (the last " + std::to_string(kStatusBandPixels) +
               " rows hold the status line)");
  return size;
}

// A frame: the presenter's drawing, with a status line (episode, step) in a band below it.
class StatusFrame final : public Presenter {
 public:
  explicit StatusFrame(Presenter& scene) : scene_(scene) {}
  void SetStatus(int episode, int episodes, int step, bool ended) {
    std::snprintf(status_, sizeof status_, "episode %d of %d   step %d%s", episode, episodes, step,
                  ended ? "   (end of episode)" : "");
  }
  void Draw(cairo_t* cr, double width, double height) override {
    static constexpr Colour kBandColour{0.93, 0.93, 0.93}, kTextColour{0.1, 0.1, 0.1};
    const double scene_height = height - kStatusBandPixels;
    cairo_save(cr);
    cairo_rectangle(cr, 0, 0, width, scene_height);
    cairo_clip(cr);
    scene_.Draw(cr, width, scene_height);
    cairo_restore(cr);
    SetColour(cr, kBandColour);
    cairo_rectangle(cr, 0, scene_height, width, kStatusBandPixels);
    cairo_fill(cr);
    SetColour(cr, kTextColour);
    DrawText(cr, 5, height - 6, status_, 12);
  }

 private:
  Presenter& scene_;
  char status_[96] = "";
};

// Thumbnails of every k-th frame for summary.png. With k automatic, k doubles (every other
// thumbnail dropped) whenever more than kMaxThumbnails would be kept, so any presentation fits.
class Summary {
 public:
  Summary(int every, CanvasSize frame)
      : automatic_(every == 0),
        every_(std::max(every, 1)),
        frame_(frame),
        thumbnail_{kThumbnailWidth, std::max(1, int(std::lround(double(kThumbnailWidth) * frame.height / frame.width)))} {}
  Summary(const Summary&) = delete;
  ~Summary() {
    for (auto& [index, surface] : thumbnails_) cairo_surface_destroy(surface);
  }

  void Offer(int frame_index, Presenter& frame) {
    if (frame_index % every_ != 0) return;
    if (int(thumbnails_.size()) == kMaxThumbnails) {
      if (!automatic_) {
        left_out_ = true;
        return;
      }
      every_ *= 2;
      std::erase_if(thumbnails_, [this](const auto& thumbnail) {
        if (thumbnail.first % every_ == 0) return false;
        cairo_surface_destroy(thumbnail.second);
        return true;
      });
      if (frame_index % every_ != 0) return;
    }
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, thumbnail_.width, thumbnail_.height);
    cairo_t* cr = cairo_create(surface);
    // Drawn at the frame's size and scaled, so the thumbnail is the frame in small.
    cairo_scale(cr, double(thumbnail_.width) / frame_.width, double(thumbnail_.height) / frame_.height);
    PaintFrame(cr, frame, frame_.width, frame_.height);
    cairo_destroy(cr);
    thumbnails_.emplace_back(frame_index, surface);
  }

  int Every() const { return every_; }
  bool LeftSomeOut() const { return left_out_; }

  void Write(const fs::path& path) const {
    const int count = std::max<int>(1, int(thumbnails_.size()));
    const int columns = std::min(count, kSummaryColumns), rows = (count + columns - 1) / columns;
    const int width = columns * (thumbnail_.width + kSummaryGapPixels) + kSummaryGapPixels;
    const int height = rows * (thumbnail_.height + kSummaryGapPixels) + kSummaryGapPixels;
    cairo_surface_t* summary = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
    cairo_t* cr = cairo_create(summary);
    static constexpr Colour kGapColour{0.6, 0.6, 0.6};
    SetColour(cr, kGapColour);
    cairo_paint(cr);
    for (std::size_t i = 0; i < thumbnails_.size(); ++i) {
      const int column = int(i) % columns, row = int(i) / columns;
      cairo_set_source_surface(cr, thumbnails_[i].second, kSummaryGapPixels + column * (thumbnail_.width + kSummaryGapPixels),
                               kSummaryGapPixels + row * (thumbnail_.height + kSummaryGapPixels));
      cairo_paint(cr);
    }
    cairo_destroy(cr);
    const cairo_status_t status = cairo_surface_write_to_png(summary, path.c_str());
    cairo_surface_destroy(summary);
    if (status != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot write " + path.string() + ": " + cairo_status_to_string(status));
  }

 private:
  bool automatic_;
  int every_;
  bool left_out_ = false;
  CanvasSize frame_, thumbnail_;
  std::vector<std::pair<int, cairo_surface_t*>> thumbnails_;  // (frame index, image)
};

bool IsPresentationFile(const fs::path& file) {
  static const std::regex kFrame("frame-[0-9]{6}\\.(png|svg)");
  const std::string name = file.filename().string();
  return name == kSummaryFile || std::regex_match(name, kFrame);
}

// Without --overwrite an earlier presentation's file stops the command; with it, they all go, so no
// stale frame of a longer presentation stays behind.
void ClearEarlierPresentation(const fs::path& folder, bool overwrite) {
  std::vector<fs::path> earlier;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && IsPresentationFile(entry.path())) earlier.push_back(entry.path());
  if (earlier.empty()) return;
  if (!overwrite)
    throw std::invalid_argument((folder / earlier.front().filename()).string() +
                                " already exists (an earlier presentation); it is kept: choose another folder with "
                                "--out DIR, or pass --overwrite to replace the frames there");
  for (const auto& file : earlier) fs::remove(file);
}

// Presents when training is done: at the end of episode M, or at the start for M = 0 (then it stops
// the run before a learning step). Exceptions (a file that cannot be written) leave Run.
class Presentation final : public ExperimentObserver {
 public:
  Presentation(ExperimentRunner& experiment, const PresentFlags& flags, CanvasSize size, fs::path folder,
               std::stop_source& stop)
      : experiment_(experiment), flags_(flags), size_(size), folder_(std::move(folder)), stop_(stop),
        summary_(flags.every, size) {}

  void ExperimentStarted() override {
    if (flags_.train_episodes != 0) return;
    Present();
    stop_.request_stop();
  }
  void StepDone() override {
    if (ReceivedStopSignal()) stop_.request_stop();
  }
  void EpisodeEnded() override {
    if (++episodes_trained_ == flags_.train_episodes) Present();
  }

  bool Presented() const { return presented_; }
  int Frames() const { return frames_; }
  bool Capped() const { return capped_; }
  const Summary& GetSummary() const { return summary_; }

 private:
  void Present() {
    presented_ = true;
    if (flags_.train_episodes > 0)
      StderrLog().info("rlbridge present: trained {} episodes; presenting", flags_.train_episodes);
    experiment_.StartPresentationEpisode();
    const auto scene = MakePresenter(experiment_.EnvironmentName(), *experiment_.PresentationEnvironmentComponent());
    if (flags_.values) scene->ShowAgentValues(&experiment_.AgentComponent());
    StatusFrame frame(*scene);
    for (int episode = 1; episode <= flags_.episodes; ++episode) {
      if (episode > 1) experiment_.StartPresentationEpisode();
      bool ended = false;
      for (int step = 0; !ended; ++step) {
        if (step > 0) ended = experiment_.PresentationStep();
        if (frames_ == flags_.max_frames) {
          capped_ = true;
          return;
        }
        if (ReceivedStopSignal()) return;
        frame.SetStatus(episode, flags_.episodes, step, ended);
        WriteFrame(frame);
      }
    }
  }

  void WriteFrame(StatusFrame& frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06d", frames_ + 1);
    WritePng(frame, size_.width, size_.height, folder_ / (std::string(name) + ".png"));
    WriteSvg(frame, size_.width, size_.height, folder_ / (std::string(name) + ".svg"));
    summary_.Offer(frames_, frame);
    ++frames_;
  }

  ExperimentRunner& experiment_;
  const PresentFlags& flags_;
  CanvasSize size_;
  fs::path folder_;
  std::stop_source& stop_;
  Summary summary_;
  int episodes_trained_ = 0;
  int frames_ = 0;
  bool presented_ = false;
  bool capped_ = false;
};

std::string PresentedList() {
  std::string names;
  for (const auto& name : PresentedEnvironments()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

int Present(const PresentFlags& flags, const CLI::App& command) {
  std::unique_ptr<ExperimentRunner> experiment;
  std::optional<OutputFolder> folder;
  CanvasSize size{};
  try {
    LoadPlugins(flags.plugins);
    if (flags.environment.empty()) throw std::invalid_argument("no environment: give --env NAME");
    if (flags.agent.empty()) throw std::invalid_argument("no agent: give --agent NAME");
    // A known environment without a presenter is refused before anything is built (the rlglue
    // proxy would wait for a connection); an unknown name is MakeExperiment's to explain.
    if (!Registry::Instance().Find(ComponentKind::kEnvironment, flags.environment).empty() &&
        !HasPresenter(flags.environment))
      throw std::invalid_argument("environment '" + flags.environment + "' has no presenter (environments with one: " +
                                  PresentedList() + ")");
    size = ParseSize(flags.size);
    ExperimentConfig config{.seed = flags.seed};
    if (!flags.problem_type.empty()) config.problem_type = ParseProblemType(flags.problem_type);
    if (flags.max_steps) config.parameters.emplace_back("experiment.steps_per_episode", std::to_string(*flags.max_steps));
    for (const auto& assignment : flags.parameters) config.parameters.push_back(ParseParameterAssignment(assignment));
    std::vector<std::string> option_names;
    for (const CLI::Option* option : command.get_options())
      for (const auto& name : option->get_lnames()) option_names.push_back("--" + name);
    for (auto& setting : ParseParameterFlags(command.remaining(), option_names)) config.parameters.push_back(setting);
    // Last, so that it wins: training is --train-episodes (one episode is begun and stopped for 0).
    config.parameters.emplace_back("experiment.episodes", std::to_string(std::max(flags.train_episodes, 1)));
    experiment = MakeExperiment(flags.agent, flags.environment, std::move(config));  // unknown names, parameters
    if (flags.values && !dynamic_cast<const TabularValues*>(&experiment->AgentComponent()))
      throw std::invalid_argument("--values: agent '" + flags.agent +
                                  "' has no table of state values (q-learning, sarsa and the tabular actor-critic have)");
    // OutputFolder only makes the folder (a relative file gives it one to make); which files of an
    // earlier presentation exist is ClearEarlierPresentation's question.
    std::vector<ReportSpec> files(1);
    files.front().file = kSummaryFile;
    OutputFlags make_only = flags.output;
    make_only.overwrite = true;
    folder = OutputFolder::Prepare(make_only, flags.environment + "-" + flags.agent + "-present", files, 1);
    ClearEarlierPresentation(folder->path(), flags.output.overwrite);
  } catch (const std::exception& e) {  // names, parameters, sizes, folders
    if (folder) folder->DiscardIfUnused();
    std::cerr << "rlbridge present: " << e.what() << "\n";
    return kExitBadInput;
  }
  StderrLog().info("rlbridge present: writing frames to {}/", folder->path().string());

  InstallStopSignalHandlers();
  std::stop_source stop;
  Presentation presentation(*experiment, flags, size, folder->path(), stop);
  ExperimentObserver* observers[] = {&presentation};
  try {
    const RunResult result = experiment->Run(observers, stop.get_token());
    if (result.outcome == RunResult::Outcome::kFailed) throw std::runtime_error(result.error);
    if (presentation.Frames() > 0) presentation.GetSummary().Write(folder->path() / kSummaryFile);
  } catch (const std::exception& e) {
    std::cerr << "rlbridge present: " << e.what() << "; wrote " << presentation.Frames() << " frames to "
              << folder->path().string() << "/\n";
    return kExitFailed;
  }
  if (const int signal_number = ReceivedStopSignal(); signal_number != 0) {
    std::cerr << "rlbridge present: stopped by signal " << signal_number << "; wrote " << presentation.Frames()
              << " frames to " << folder->path().string() << "/\n";
    return 128 + signal_number;
  }
  if (!presentation.Presented()) {
    std::cerr << "rlbridge present: training ended before episode " << flags.train_episodes
              << " (experiment.total_steps?); nothing presented\n";
    return kExitFailed;
  }
  if (presentation.Capped())
    StderrLog().warn("rlbridge present: stopped at --max-frames {}; raise it, or lower --episodes or --max-steps",
                     flags.max_frames);
  if (presentation.GetSummary().LeftSomeOut())
    StderrLog().warn("rlbridge present: summary.png holds the first {} of every {} frames; raise --every to see all",
                     kMaxThumbnails, presentation.GetSummary().Every());
  StderrLog().info("rlbridge present: wrote {} frames (frame-NNNNNN.png and .svg) and {} (every {} frames) to {}/",
                   presentation.Frames(), kSummaryFile, presentation.GetSummary().Every(), folder->path().string());
  return 0;
}

void AddPresentCommand(CLI::App& root, int& exit_code) {
  auto flags = std::make_shared<PresentFlags>();
  CLI::App* command =
      root.add_subcommand("present", "train an agent, then draw its policy's episodes as PNG and SVG frames");
  command->allow_extras();  // --agent.NAME VALUE and friends (parameter_flags.h)
  command->footer(std::string(kPresentFooter) + "\n\n" + kPluginFooter);
  command->add_option("--env", flags->environment, "environment name (one with a presenter: `rlbridge list`)");
  command->add_option("--agent", flags->agent, "agent name (`rlbridge list`)");
  command->add_option("--episodes", flags->episodes, "episodes to present (default 1)")->check(CLI::Range(1, 10000));
  command->add_option("--train-episodes", flags->train_episodes, "episodes to learn first; 0 = untrained (default)")
      ->check(CLI::Range(0, 100000000));
  command->add_option("--seed", flags->seed, "master seed (default 0): the same seed writes the same files");
  command->add_option("--size", flags->size, "frame size WIDTHxHEIGHT in pixels, status line included (default 400x400)");
  command->add_option("--every", flags->every, "summary.png shows every K-th frame (default: at most 48 frames)")
      ->check(CLI::Range(1, kMaxFramesLimit));
  command->add_option("--max-frames", flags->max_frames, "stop after this many frames (default 2000)")
      ->check(CLI::Range(1, kMaxFramesLimit));
  command->add_option("--max-steps", flags->max_steps, "step limit per episode (experiment.steps_per_episode)")
      ->check(CLI::Range(1, 100000000));
  command->add_flag("--values", flags->values,
                    "also draw the agent's state values and greedy actions (tabular agents; the grid shows them)");
  command->add_option("--param", flags->parameters, "parameter PATH=VALUE, repeatable (agent.epsilon=0.2)");
  command->add_option("--problem-type", flags->problem_type,
                      "int-int, double-int or double-double: which registration to pair when both names exist for "
                      "several (random, actor-critic); default: the one they share");
  AddOutputFlags(*command, flags->output);
  for (CLI::Option* option : command->get_options())
    if (option->get_name() != "--param") option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  AddPluginFlag(*command, flags->plugins);  // after: repeatable, every file loads
  command->callback([flags, command, &exit_code] { exit_code = Present(*flags, *command); });
}

}  // namespace
}  // namespace rlbridge::cli

RLBRIDGE_COMMAND(rlbridge::cli::AddPresentCommand);
