#include "app/cli.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/check.h"
#include "app/dataset_cmd.h"
#include "app/factory.h"
#include "app/charts.h"
#include "app/figure.h"
#include "app/interrupt.h"
#include "app/learning.h"
#include "app/stats.h"
#include "app/knowledge_json.h"
#include "app/outputs.h"
#include "app/render_cmd.h"
#include "app/scenario.h"
#include "app/strict_parse.h"
#include "app/study.h"
#include "app/sweep.h"
#include "app/sweep_cmd.h"
#include "app/view/demo.h"
#include "app/view/viewer.h"
#include "loop/trace.h"
#include "pil/policy.h"
#include "vision/gesture_detector.h"

namespace app {
namespace {

namespace fs = std::filesystem;

// a message as printed: at most 1000 bytes, whatever a value or a name in it holds (the
// readers quote excerpts; this also bounds names that lower layers quote whole)
std::string bounded(const char* what) {
  std::string s(what);
  if (s.size() <= 1000) return s;
  std::size_t cut = 1000;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "... (" + std::to_string(s.size()) + " bytes, cut)";
}

// a seed as the scenario file takes it: 0 to 2^64 - 1, digits only
const CLI::Validator kSeed(
    [](std::string& s) {
      return strict_u64(s) ? std::string()
                           : "expected a non-negative integer up to 18446744073709551615, got '" +
                                 s.substr(0, 40) + "'";
    },
    "SEED");

// a finite decimal number in [lo, hi] (CLI::Range lets NaN through)
CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) {
        const auto v = strict_double(s);
        if (v && *v >= lo && *v <= hi) return std::string();
        std::ostringstream m;
        m << "expected a number in [" << lo << ", " << hi << "], got '" << s.substr(0, 40) << "'";
        return m.str();
      },
      "NUMBER");
}

struct RunArgs {
  std::string scenario, out = "out", method, world, perception, learnt, dump_images;
  std::uint64_t seed = 0;
  double rate = -1.0;
  double noise_scale = -1.0;  // < 0: the scenario's camera.sensor.noise_scale
  bool seed_set = false, quiet = false, dump_state = false;
};

// "WxH" -> width, height; throws InputError
void parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  try {
    if (x != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int W = std::stoi(s.substr(0, x), &a), H = std::stoi(s.substr(x + 1), &b);
      if (a == x && b == s.size() - x - 1 && W > 0 && H > 0) {
        w = W;
        h = H;
        return;
      }
    }
  } catch (const std::exception&) {
  }
  throw InputError("--size: expected WIDTHxHEIGHT, got '" + s + "'");
}

int cmd_run(const RunArgs& a) {
  Scenario sc = load_scenario(a.scenario.empty() ? default_scenario() : a.scenario);
  if (a.noise_scale >= 0) sc.camera.sensor.noise_scale = a.noise_scale;
  EpisodeSpec spec = default_spec(sc);
  if (!a.method.empty()) {
    if (!canonical_method(a.method))
      throw InputError(std::string("--method: expected ") + kMethodForms + ", got '" +
                       a.method.substr(0, 40) + "'");
    spec.method = a.method;
  }
  if (a.seed_set) spec.seed = a.seed;
  if (a.rate >= 0.0) spec.detection_rate = a.rate;
  if (!a.world.empty()) spec.world = a.world;
  if (!a.perception.empty()) spec.perception = a.perception;

  pil::Knowledge start;
  spec.start = start_from(sc, a.learnt, start);
  if (!a.learnt.empty()) spec.start_name = "--learnt: " + a.learnt;

  std::ostringstream state;
  if (a.dump_state && spec.world != "physical")
    throw InputError("--dump-state: body poses come from the physical world (--world physical)");
  if (a.dump_state) spec.dump_state = &state;
  if (!a.dump_images.empty() && spec.world != "physical")
    throw InputError("--dump-images: images come from the physical world (--world physical)");
  if (!a.dump_images.empty()) check_out_dir(a.dump_images, "--dump-images");
  check_out_dir(a.out, "--out");
  spec.dump_images = a.dump_images;
  loop::Timeline timeline;
  spec.timeline = &timeline;
  const EpisodeRun run = run_episode(sc, spec);
  std::ostringstream timeline_out;
  loop::write_timeline_jsonl(timeline_out, timeline.events());
  std::ostringstream trace;
  loop::write_trace_tsv(trace, run.result.trace, sc.vocab.vocab());
  nlohmann::json metrics = metrics_json(sc, spec, run.result);
  for (const auto& [k, v] : run.world_metrics) {
    if (k != "sim_time_s" && v == static_cast<double>(static_cast<long long>(v)))
      metrics[k] = static_cast<long long>(v);  // counts
    else
      metrics[k] = v;
  }
  std::vector<std::pair<std::string, std::string>> files{
      {"trace.tsv", trace.str()},
      {"metrics.json", metrics.dump(2) + "\n"},
      {"learnt.json", knowledge_to_json(run.learnt).dump(1) + "\n"},
      {"learning.csv", learning_csv(learning_curve(run.result.trace))},
      {"timeline.jsonl", timeline_out.str()}};
  if (a.dump_state) files.push_back({"state.jsonl", state.str()});
  write_files(a.out, files);
  if (!a.quiet) {
    std::cout << summary_text(sc, spec, run.result);
    std::cout << "  wrote " << (fs::path(a.out) / "trace.tsv").string() << ", metrics.json, "
              << "learnt.json, learning.csv, timeline.jsonl"
              << (a.dump_state ? ", state.jsonl" : "") << "\n";
  }
  return 0;
}

// every file is checked and reported, whatever an earlier one did; the status is 2 if a file
// was bad input, else 3 if one met an internal error, else 1 if an expectation missed
int cmd_check(const std::vector<std::string>& files) {
  bool bad = false, broken = false, missed = false;
  for (const auto& f : files) {
    try {
      const Scenario sc = load_scenario(f);
      EpisodeSpec spec = default_spec(sc);
      pil::Knowledge start;
      spec.start = start_from(sc, "", start);
      const EpisodeRun run = run_episode(sc, spec);
      const CheckOutcome c = evaluate(sc, run.result, run.world_metrics);
      std::cout << "check " << f << ": " << (c.missed ? "MISSED " : "passed ")
                << (c.checked - c.missed) << "/" << c.checked << "\n"
                << c.report;
      missed = missed || c.missed;
    } catch (const InputError& e) {
      std::cerr << "pilsim check: " << bounded(e.what()) << "\n";
      bad = true;
    } catch (const std::exception& e) {
      std::cerr << "pilsim check: " << f << ": error: " << bounded(e.what()) << "\n";
      broken = true;
    }
  }
  return bad ? 2 : broken ? 3 : missed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "pilsim: a simulator of human-robot collaboration with the Proactive "
      "Incremental Learning framework"};
  cli.require_subcommand(1);

  RunArgs ra;
  auto* run = cli.add_subcommand("run",
                                 "run one episode and write trace.tsv, metrics.json, "
                                 "learnt.json");
  run->add_option("scenario", ra.scenario,
                  "scenario file (default assets/scenes/table_assembly.json)");
  run->add_option("--out", ra.out, "output folder")->capture_default_str();
  run->add_option("--method", ra.method,
                  "pil2, pil1, reactive, oracle, irl1[@alpha], irl2[@alpha]");
  run->add_option("--seed", ra.seed, "episode seed")->check(kSeed)->each([&](const std::string&) {
    ra.seed_set = true;
  });
  run->add_option("--detection-rate", ra.rate, "detection rate d")->check(number_in(0.0, 1.0));
  run->add_option("--world", ra.world, "symbolic or physical")
      ->check(CLI::IsMember({"symbolic", "physical"}));
  run->add_option("--perception", ra.perception, "oracle or camera")
      ->check(CLI::IsMember({"oracle", "camera"}));
  run->add_option("--learnt", ra.learnt, "start from the associations of a learnt.json");
  run->add_option("--noise-scale", ra.noise_scale,
                  "camera perception: the head camera's sensor noise (0 ideal, 1 the scenario's "
                  "camera.sensor)")
      ->check(number_in(0.0, 10.0));
  run->add_flag("--dump-state", ra.dump_state,
                "physical world: write state.jsonl, the body poses after every action and gaze");
  run->add_option("--dump-images", ra.dump_images,
                  "physical world: write the head and overview views at every step into this "
                  "folder (step_NNNN_{start,gaze,end}_{head,overview}_{rgb,depth,ids}.png)");
  run->add_flag("--quiet,-q", ra.quiet, "print nothing");

  SweepArgs sa;
  auto* sweep =
      cli.add_subcommand("sweep", "the experiment of section 4.1: methods x rates x reps");
  sweep->add_option("scenario", sa.scenario,
                    "scenario file (default assets/scenes/table_assembly.json)");
  sweep->add_option("--out", sa.out, "output folder")->capture_default_str();
  sweep->add_option("--methods", sa.methods,
                    "comma-separated methods (default: all of figure 4 and oracle)")
      ->each([&](const std::string&) { sa.methods_set = true; });
  sweep->add_option("--rates", sa.rates, "comma-separated detection rates (default 0.6,0.8,1.0)")
      ->each([&](const std::string&) { sa.rates_set = true; });
  sweep->add_option("--noise-scales", sa.noise_scales,
                    "comma-separated noise scales of the head camera: the conditions of a "
                    "--perception camera sweep, whose detection rate is measured")
      ->each([&](const std::string&) { sa.noise_scales_set = true; });
  sweep->add_option("--reps", sa.reps, "repetitions per method and rate (default 20)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--jobs", sa.jobs, "parallel jobs (default: all cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--seed", sa.seed, "base seed")->check(kSeed)->each([&](const std::string&) {
    sa.seed_set = true;
  });
  sweep->add_option("--world", sa.world, "symbolic or physical")->capture_default_str();
  sweep->add_option("--perception", sa.perception, "oracle or camera (physical world only)")
      ->capture_default_str();
  sweep->add_option("--shard", sa.shard,
                    "K/N: run the K-th of N shares of the grid (pilsim merge combines them)");
  sweep->add_flag("--resume", sa.resume,
                  "skip the episodes whose files are already in OUT/episodes");
  sweep->add_option("--status", sa.status,
                    "report on a sweep's folder (done, running, failed, time left) and stop");
  sweep->add_flag("--quiet,-q", sa.quiet, "print nothing");

  MergeArgs ma;
  auto* merge = cli.add_subcommand(
      "merge", "combine the shard folders of a sweep into results.csv, summary.json, figures");
  merge->add_option("dirs", ma.dirs, "the shards' --out folders")->required();
  merge->add_option("--out", ma.out, "output folder")->capture_default_str();
  merge->add_flag("--quiet,-q", ma.quiet, "print nothing");

  std::vector<std::string> check_files;
  auto* check =
      cli.add_subcommand("check", "run scenarios and compare them with their expect blocks");
  check->add_option("scenarios", check_files, "scenario files")->required();

  RenderArgs rna;
  auto* render_sc = cli.add_subcommand(
      "render", "draw what a camera sees of the scenario's physical world, as PNGs");
  render_sc->add_option("scenario", rna.scenario,
                        "scenario file (default assets/scenes/table_assembly.json)");
  render_sc->add_option("--camera", rna.cameras, "head, overview (repeatable)")
      ->check(CLI::IsMember({"head", "overview"}));
  render_sc->add_option("--out", rna.out, "output folder")->capture_default_str();
  render_sc->add_flag("--quiet,-q", rna.quiet, "print nothing");

  DatasetArgs dsa;
  auto* dataset_sc = cli.add_subcommand(
      "dataset", "render labelled gesture images of the user's hand (head camera) with their truth");
  dataset_sc->add_option("scenario", dsa.scenario,
                         "scenario file (default assets/scenes/table_assembly.json)");
  dataset_sc->add_option("--out", dsa.out, "output folder (new or empty)")->required();
  dataset_sc->add_option("--n", dsa.n, "samples")->capture_default_str()->check(CLI::Range(1, 1000000));
  dataset_sc->add_option("--seed", dsa.seed, "seed")->capture_default_str()->check(kSeed);
  dataset_sc->add_option("--split", dsa.split, "users and lighting: train, held_out or any")
      ->capture_default_str()
      ->check(CLI::IsMember({"train", "held_out", "shifted", "any"}));
  dataset_sc->add_option("--noise-scale", dsa.noise_scale,
                         "the head camera's sensor noise (0 ideal; default the scenario's, 1)")
      ->check(number_in(0.0, 10.0));
  std::ostringstream held_leg_help;
  held_leg_help << "the share of the views in which Robin holds a leg across the line of sight "
                   "(default "
                << kHeldLegShare << ")";
  dataset_sc->add_option("--held-leg-share", dsa.held_leg_share, held_leg_help.str())
      ->check(number_in(0.0, 1.0));
  dataset_sc->add_flag("--quiet,-q", dsa.quiet, "print nothing");

  TrainArgs tra;
  auto* train_sc =
      cli.add_subcommand("train-detector", "train the gesture detector's classifier on a dataset");
  train_sc->add_option("dir", tra.dir, "dataset folder (pilsim dataset)")->required();
  train_sc->add_option("--out", tra.out, "model file")->capture_default_str();
  train_sc->add_option("--noise-scale", tra.noise_scales,
                       "train on an ideal dataset's samples through the sensor at each of these "
                       "noise scales")
      ->delimiter(',')
      ->check(number_in(0.0, 10.0));
  train_sc->add_option("--scenario", tra.scenario, "the scenario whose camera.sensor is applied");
  train_sc->add_flag("--quiet,-q", tra.quiet, "print nothing");

  EvalArgs eva;
  auto* eval_sc = cli.add_subcommand(
      "eval-detector", "accuracy, confusion matrix and pointing error of the detector on a dataset");
  eval_sc->add_option("dir", eva.dir, "dataset folder (pilsim dataset)")->required();
  eval_sc->add_option("--model", eva.model,
                      "model file (default assets/models/gesture_detector.yml.gz)");
  eval_sc->add_option("--json", eva.json, "where to write the figures (default DIR/eval.json)");
  std::ostringstream eval_threshold;
  eval_threshold << "confidence threshold of every class (default "
                 << vision::DetectorOptions{}.confidence_threshold << ", "
                 << vision::DetectorOptions{}.pointing_threshold
                 << " for pointing: the detector's, camera.threshold and camera.pointing_threshold)";
  eval_sc->add_option("--threshold", eva.threshold, eval_threshold.str())
      ->check(number_in(0.0, 1.0));
  eval_sc->add_option("--pointing-threshold", eva.pointing_threshold,
                      "a pointing reading's confidence threshold (after --threshold)")
      ->check(number_in(0.0, 1.0));
  eval_sc->add_option("--noise-scale", eva.noise_scales,
                      "evaluate at these sensor noise scales (a dataset made with --noise-scale 0; "
                      "several: a sweep, with DIR/noise_sweep.png)")
      ->delimiter(',')
      ->check(number_in(0.0, 10.0));
  eval_sc->add_option("--scenario", eva.scenario, "the scenario whose camera.sensor is applied");
  eval_sc->add_option("--misses", eva.misses,
                      "a new or empty folder for a picture of each frame not read right, as the "
                      "detector got it (the first noise scale)");
  eval_sc->add_flag("--quiet,-q", eva.quiet, "print nothing");

  view::ViewArgs va;
  std::uint64_t view_seed = 0;
  std::string view_size;
  auto* view_sc = cli.add_subcommand(
      "view", "a desktop window over the physical world: panels, gaze cues, you as the user");
  view_sc->add_option("scenario", va.scenario,
                      "scenario file (default assets/scenes/table_assembly.json)");
  view_sc->add_option("--method", va.method, "the method (default: the scenario's)");
  view_sc->add_option("--seed", view_seed, "episode seed (default: the scenario's)")
      ->check(kSeed)
      ->each([&](const std::string&) { va.seed = view_seed; });
  view_sc->add_option("--size", view_size, "window size WxH (default 1280x800)");
  view_sc->add_option("--frames", va.frames, "run N frames, then close (scripted; 0: until closed)")
      ->check(CLI::Range(0, 10000000));
  view_sc->add_flag("--realtime", va.realtime,
                    "with --frames: play as a window does (the episode never waited for), to "
                    "measure the frame rate while it plays");
  view_sc->add_option("--screenshot", va.screenshot, "save the last frame's window image (PNG)");
  view_sc->add_option("--keys", va.keys, "scripted keys FRAME:KEY,... (e.g. 0:3,5:d,9:space)");
  view_sc->add_option("--report", va.report, "write a JSON summary of the panels at the end");
  view_sc->add_option("--steps", va.max_steps, "stop the episode after N trace rows (0: all)")
      ->check(CLI::Range(0, 100000));
  view_sc->add_option("--speed", va.speed, "pauses per 0.8 s (default 1)")
      ->check(number_in(0.125, 16.0));
  view_sc->add_flag("--paused", va.paused, "start paused");
  view_sc->add_flag("--person", va.person, "you play the user: the robot waits for your keys");
  view_sc->add_flag("--alternate-face", va.alternate_face,
                    "follow each action gaze with a face gaze (the paper's section 5)");
  view_sc->add_option("--perception", va.perception, "oracle or camera (default: the scenario's)")
      ->check(CLI::IsMember({"oracle", "camera"}));
  view_sc->add_option("--noise-scale", va.noise_scale,
                      "camera perception: the head camera's sensor noise (0 ideal)")
      ->check(number_in(0.0, 10.0));
  view_sc->add_flag("--quiet,-q", va.quiet, "print nothing");

  view::DemoArgs da;
  std::uint64_t demo_seed = 0;
  std::string demo_size;
  auto* demo_sc = cli.add_subcommand(
      "demo", "teaching demos: 'gaze' renders an episode with its gaze cues as video and PNGs");
  demo_sc->add_option("what", da.what, "the demo: gaze")->required()->check(CLI::IsMember({"gaze"}));
  demo_sc->add_option("scenario", da.scenario,
                      "scenario file (default assets/scenes/table_assembly.json)");
  demo_sc->add_option("--out", da.out, "output folder (demo.mp4 or demo.avi, frames/NNNN.png)")
      ->capture_default_str();
  demo_sc->add_option("--method", da.method, "the method (default: the scenario's)");
  demo_sc->add_option("--seed", demo_seed, "episode seed (default: the scenario's)")
      ->check(kSeed)
      ->each([&](const std::string&) { da.seed = demo_seed; });
  demo_sc->add_option("--steps", da.steps, "trace rows to show (0: the whole episode)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  demo_sc->add_option("--size", demo_size, "image size WxH (default 960x720)");
  demo_sc->add_option("--fps", da.fps, "video frames per second")->capture_default_str();
  demo_sc->add_flag("--real-time", da.real_time,
                    "pace the video in simulated time: each picture held until the next pause");
  demo_sc->add_option("--video", da.video, "auto (MP4 where OpenCV can write it, else AVI), mp4 or avi")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "mp4", "avi"}));
  demo_sc->add_flag("!--no-inset", da.inset, "leave out the head camera's inset");
  demo_sc->add_flag("--alternate-face", da.alternate_face,
                    "follow each action gaze with a face gaze (the paper's section 5)");
  demo_sc->add_option("--perception", da.perception, "oracle or camera (default: the scenario's)")
      ->check(CLI::IsMember({"oracle", "camera"}));
  demo_sc->add_flag("--quiet,-q", da.quiet, "print nothing");

  // a first word that is no option and no subcommand is named (CLI11 says only that a
  // subcommand is required)
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "pilsim: unknown subcommand '" << std::string(argv[1]).substr(0, 40)
                << "' (expected one of " << names << "; see pilsim --help)\n";
      return 2;
    }
  }
  install_interrupt_handlers();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run) return cmd_run(ra);
    if (*sweep) return cmd_sweep(sa);
    if (*merge) return cmd_merge(ma);
    if (*check) return cmd_check(check_files);
    if (*render_sc) return cmd_render(rna, default_scenario());
    if (*dataset_sc) return cmd_dataset(dsa, default_scenario());
    if (*train_sc) return cmd_train_detector(tra, default_scenario());
    if (*eval_sc) return cmd_eval_detector(eva, default_scenario());
    if (*view_sc) {
      if (!view_size.empty()) parse_size(view_size, va.width, va.height);
      return view::cmd_view(va, default_scenario());
    }
    if (*demo_sc) {
      if (!demo_size.empty()) parse_size(demo_size, da.width, da.height);
      check_out_dir(da.out, "--out");
      return view::cmd_demo(da, default_scenario());
    }
  } catch (const InputError& e) {
    std::cerr << "pilsim: " << bounded(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pilsim: error: " << bounded(e.what()) << "\n";
    return 3;
  }
  return 0;
}

}  // namespace app
