#include "app/dataset_cmd.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <unistd.h>

#include "app/factory.h"
#include "app/json_reader.h"
#include "app/miss_picture.h"
#include "app/outputs.h"
#include "app/render_cmd.h"
#include "render/context.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "perception/scene_view.h"
#include "app/noise_sweep.h"

namespace app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// 2: each sample's _known.png and _workspace.png (what Robin knows of the view)
constexpr const char* kFormat = "pilsim-gestures-2";
// training: a candidate with a point this near the true palm centre (m) is the hand; one
// with none nearer than kClearOfThePalm is not a hand (between: left out)
constexpr double kOnThePalm = 0.035;
constexpr double kClearOfThePalm = 0.06;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d to_vec(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

perception::Split parse_split(const std::string& s) {
  if (s == "train") return perception::Split::train;
  if (s == "held_out") return perception::Split::held_out;
  if (s == "shifted") return perception::Split::shifted;
  if (s == "any") return perception::Split::any;
  throw InputError("--split: expected train, held_out, shifted or any, got '" + s + "'");
}

std::string stem(int i) {
  std::ostringstream s;
  s << std::setw(5) << std::setfill('0') << i;
  return s.str();
}

// one labelled view of a dataset as read back
struct Labelled {
  std::string id;
  int index = 0;  // i of the sample (its streams)
  int gesture = 0;
  double visible = 1.0;   // the share of the hand's pixels seen (1 where not recorded)
  Eigen::Vector2d motion_px = Eigen::Vector2d::Zero();
  vision::PinholeCamera cam;
  perception::GestureTruth truth;
};

struct Dataset {
  std::string dir;
  json meta;
  std::vector<Labelled> items;
};

Dataset read_dataset(const std::string& dir) {
  Dataset d;
  d.dir = dir;
  const fs::path meta = fs::path(dir) / "dataset.json";
  std::ifstream m(meta);
  if (!m) throw InputError(meta.string() + ": no dataset here (expected dataset.json)");
  try {
    d.meta = json::parse(m);
    const std::string format = d.meta.value("format", "");
    if (format != kFormat)
      throw InputError(meta.string() + ": format: expected '" + kFormat + "', got '" + format +
                       "'" +
                       (format == "pilsim-gestures-1"
                            ? " (a dataset made before the samples kept what Robin knows of "
                              "each view; make it again with pilsim dataset)"
                            : ""));
  } catch (const json::exception& e) {
    throw InputError(meta.string() + ": " + e.what());
  }
  const fs::path labels = fs::path(dir) / "labels.jsonl";
  std::ifstream l(labels);
  if (!l) throw InputError(labels.string() + ": cannot be read");
  std::string line;
  int no = 0;
  const double fx = d.meta.at("fx"), fy = d.meta.at("fy"), cx = d.meta.at("cx"),
               cy = d.meta.at("cy");
  while (std::getline(l, line)) {
    ++no;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      Labelled it;
      it.id = j.at("id").get<std::string>();
      it.index = std::stoi(it.id);
      if (j.contains("motion_px"))
        it.motion_px = {j.at("motion_px").at(0).get<double>(), j.at("motion_px").at(1).get<double>()};
      const auto g = vision::gesture_from_name(j.at("gesture").get<std::string>());
      if (!g || *g < 0) throw InputError("unknown gesture '" + j.at("gesture").dump() + "'");
      it.gesture = *g;
      it.visible = j.value("visible", 1.0);
      it.cam.fx = fx;
      it.cam.fy = fy;
      it.cam.cx = cx;
      it.cam.cy = cy;
      const json& X = j.at("X_WC");
      Eigen::Matrix4d M;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) M(r, c) = X.at(4 * r + c).get<double>();
      it.cam.X_WC.matrix() = M;
      it.truth.gesture = static_cast<sim::Gesture>(it.gesture);
      it.truth.palm_W = to_vec(j.at("palm"));
      if (j.contains("target") && !j.at("target").is_null())
        it.truth.target = to_vec(j.at("target"));
      d.items.push_back(std::move(it));
    } catch (const json::exception& e) {
      throw InputError(labels.string() + ": line " + std::to_string(no) + ": " + e.what());
    } catch (const std::logic_error& e) {  // stoi
      throw InputError(labels.string() + ": line " + std::to_string(no) + ": id: " + e.what());
    } catch (const InputError& e) {
      throw InputError(labels.string() + ": line " + std::to_string(no) + ": " + e.what());
    }
  }
  if (d.items.empty()) throw InputError(labels.string() + ": no samples");
  return d;
}

// a sample's images: colour and depth, and what Robin knows of the view (its bodies' and the
// empty workspace's depth, m); then, as the detector is given them, the depth with what it
// knows blanked and the occluders
struct Images {
  cv::Mat rgb, depth, known, workspace, occluders;
};

cv::Mat read_depth(const std::string& file) {
  cv::Mat depth = cv::imread(file, cv::IMREAD_UNCHANGED);
  if (depth.empty() || depth.type() != CV_16UC1)
    throw InputError(file + ": cannot be read as 16-bit depth");
  return depth;
}

Images read_images(const Dataset& d, const Labelled& it) {
  const std::string base = (fs::path(d.dir) / it.id).string();
  Images im;
  im.rgb = cv::imread(base + "_rgb.png", cv::IMREAD_COLOR);
  if (im.rgb.empty()) throw InputError(base + "_rgb.png: cannot be read");
  im.depth = read_depth(base + "_depth.png");
  read_depth(base + "_known.png").convertTo(im.known, CV_32FC1, 0.001);
  read_depth(base + "_workspace.png").convertTo(im.workspace, CV_32FC1, 0.001);
  return im;
}

// the dataset's own noise scale (what its images went through)
double dataset_noise(const Dataset& d) { return d.meta.value("noise_scale", 0.0); }

// the frame the detector gets: the images as stored (scale < 0), or an ideal dataset's images
// through the sensor at `scale`, with the sample's own sensor stream; then what Robin knows of
// the view blanked from the depth, as in the loop
Images sensed_images(const Dataset& d, const Labelled& it, double scale,
                     const perception::SensorSpec& spec, const std::string& stream) {
  Images im = read_images(d, it);
  perception::SensorSpec sp = spec;
  sp.noise_scale = scale < 0 ? dataset_noise(d) : scale;
  render::Frame f;
  f.rgb = im.rgb;
  im.depth.convertTo(f.depth, CV_32FC1, 0.001);
  if (scale >= 0) {
    perception::SensorMotion m;
    m.px = it.motion_px;
    const std::string base = (fs::path(d.dir) / it.id).string();
    m.mask = cv::imread(base + "_moving.png", cv::IMREAD_GRAYSCALE);
    if (m.mask.empty() && it.motion_px.norm() > 0)
      throw InputError(base + "_moving.png: cannot be read");
    pil::Rng rng = pil::Rng::derive(d.meta.value("seed", std::uint64_t{1}), stream);
    perception::apply_sensor(f, sp, m, rng);
  }
  const RobotDepth r = robot_depth(f.depth, im.known, im.workspace, sp);
  im.rgb = f.rgb;
  im.depth = r.depth;
  im.occluders = r.occluders;
  return im;
}

// the noise scales a command applies to a dataset: its images as stored ({-1}), or the
// scales given, which need an ideal dataset
std::vector<double> scales_for(const Dataset& d, const std::vector<double>& given) {
  if (given.empty()) return {-1.0};
  if (dataset_noise(d) != 0.0)
    throw InputError(d.dir + ": --noise-scale needs a dataset of ideal images (pilsim dataset "
                     "--noise-scale 0); this one was made at noise scale " +
                     std::to_string(dataset_noise(d)));
  return given;
}

}  // namespace

std::string default_detector_model() {
  return (fs::path(asset_root()) / "assets/models/gesture_detector.yml.gz").string();
}

int cmd_dataset(const DatasetArgs& a, const std::string& default_scenario) {
  if (a.out.empty()) throw InputError("dataset: --out DIR is required");
  if (a.n < 1) throw InputError("--n: expected at least 1 sample");
  const perception::Split split = parse_split(a.split);
  if (fs::exists(a.out) && !(fs::is_directory(a.out) && fs::is_empty(a.out)))
    throw InputError(a.out + ": exists and is not an empty folder");
  Scenario sc = load_scenario(a.scenario.empty() ? default_scenario : a.scenario);
  if (a.noise_scale >= 0) sc.camera.sensor.noise_scale = a.noise_scale;
  GestureScene scene(sc);
  const double held_leg_share = a.held_leg_share < 0 ? kHeldLegShare : a.held_leg_share;
  scene.set_held_leg_share(held_leg_share);
  if (!a.quiet) std::cerr << "pilsim dataset: " << scene.driver() << "\n";
  const render::Intrinsics K = intrinsics(sc);
  // everything goes into a temporary folder beside the output, this process's own (another
  // run into the same --out meanwhile does not write into it), renamed at the end
  const fs::path out = fs::absolute(a.out);
  const fs::path tmp =
      out.parent_path() / (out.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    std::ostringstream labels;
    for (int i = 0; i < a.n; ++i) {
      const GestureScene::Sample s = scene.sample(a.seed, i, split, sc.camera.sensor);
      const std::string id = stem(i);
      render::write_png(s.view.frame.rgb, (tmp / (id + "_rgb.png")).string());
      render::write_png(render::depth_to_mm16(s.view.frame.depth),
                        (tmp / (id + "_depth.png")).string());
      // what moves during the exposure, for applying the sensor to an ideal dataset later
      render::write_png(s.motion.mask, (tmp / (id + "_moving.png")).string());
      // what Robin knows of the view, blanked from the depth before the detector sees it
      render::write_png(render::depth_to_mm16(s.known), (tmp / (id + "_known.png")).string());
      render::write_png(render::depth_to_mm16(s.workspace), (tmp / (id + "_workspace.png")).string());
      const perception::GestureTruth& t = s.view.truth;
      const sim::HandShape& h = t.hand.world;
      json j;
      j["id"] = id;
      j["split"] = perception::split_name(split);
      j["gesture"] = sim::gesture_name(t.gesture);
      j["target"] = t.target ? vec(*t.target) : json(nullptr);
      j["palm"] = vec(t.palm_W);
      j["palm_normal"] = vec(h.palm_normal);
      j["ray_origin"] = vec(h.index_ray_origin);
      j["ray_dir"] = vec(h.index_ray_dir);
      j["thumb_dir"] = vec(h.thumb_dir);
      j["in_view"] = t.in_view;
      j["visible"] = s.visible;
      j["velocity"] = vec(s.velocity);
      j["motion_px"] = json::array({s.motion.px.x(), s.motion.px.y()});
      json X = json::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) X.push_back(s.view.camera.X_WC.matrix()(r, c));
      j["X_WC"] = X;
      json q = json::array();
      for (double v : t.hand.q) q.push_back(v);
      j["joints"] = q;
      const sim::HandParams& p = s.user.hand;
      const perception::SceneVariation& v = s.user.scene;
      j["user"] = {{"length", p.length},
                   {"skin", vec(p.skin)},
                   {"wrist_offset", vec(p.wrist_offset)},
                   {"pose_noise", p.pose_noise}};
      j["scene"] = {{"light_direction", vec(v.light.direction)},
                    {"light_colour", vec(v.light.colour)},
                    {"ambient", vec(v.light.ambient)},
                    {"background", vec(v.background)},
                    {"shirt", vec(v.shirt)},
                    {"distance", v.distance},
                    {"offset", vec(v.offset)},
                    {"gaze_offset", vec(s.gaze_offset)},
                    {"held_leg", v.held_leg.has_value()}};
      labels << j.dump() << "\n";
      if (!a.quiet && (i + 1) % 100 == 0) std::cerr << "  " << (i + 1) << "/" << a.n << "\n";
    }
    json meta = {{"format", kFormat},
                 {"n", a.n},
                 {"seed", a.seed},
                 {"split", perception::split_name(split)},
                 {"noise_scale", sc.camera.sensor.noise_scale},
                 {"held_leg_share", held_leg_share},
                 {"width", K.width},
                 {"height", K.height},
                 {"fx", K.fx},
                 {"fy", K.fy},
                 {"cx", K.cx},
                 {"cy", K.cy},
                 {"gestures", json::array()}};
    for (int g = 0; g < vision::kGestures; ++g) meta["gestures"].push_back(vision::gesture_name(g));
    write_files(tmp.string(),
                {{"labels.jsonl", labels.str()}, {"dataset.json", meta.dump(2) + "\n"}});
    if (fs::exists(out)) {
      if (!(fs::is_directory(out) && fs::is_empty(out)))
        throw InputError(a.out + ": another run wrote it meanwhile (it exists and is not an "
                         "empty folder); nothing written");
      fs::remove(out);  // the empty folder it was
    }
    fs::rename(tmp, out);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  if (!a.quiet) std::cout << "  wrote " << a.n << " samples into " << a.out << "\n";
  return 0;
}

int cmd_train_detector(const TrainArgs& a, const std::string& default_scenario) {
  const Dataset d = read_dataset(a.dir);
  const std::vector<double> scales = scales_for(d, a.noise_scales);
  const perception::SensorSpec spec =
      load_scenario(a.scenario.empty() ? default_scenario : a.scenario).camera.sensor;
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;  // the scene the samples were drawn in
  vision::GestureDetector det(opt);
  std::vector<std::vector<float>> X;
  std::vector<int> y;
  int missed = 0, others = 0;
  for (const Labelled& it : d.items)
    for (std::size_t k = 0; k < scales.size(); ++k) {
      // each scale its own draws, apart from the evaluation's ("sensor/i")
      const Images im = sensed_images(
          d, it, scales[k], spec, "sensor_train/" + std::to_string(it.index) + "/" + std::to_string(k));
      // every candidate the detector looks at: the one on the palm is the hand and learns the
      // gesture shown, one clear of it (a sleeve, a leg, the body) learns "not a hand"
      bool hand = false;
      for (const vision::HandObservation& o :
           det.observe_candidates(im.rgb, im.depth, it.cam, im.occluders)) {
        double near = 1e9;
        for (const Eigen::Vector3d& p : o.points_W) near = std::min(near, (p - it.truth.palm_W).norm());
        if (near < kOnThePalm) {
          X.push_back(o.features);
          y.push_back(it.gesture);
          hand = true;
        } else if (near > kClearOfThePalm) {
          X.push_back(o.features);
          y.push_back(vision::GestureDetector::kNotAHand);
          ++others;
        }
      }
      if (!hand) ++missed;
    }
  if (X.empty()) throw InputError(a.dir + ": no hand found in any sample");
  det.train(X, y);
  const fs::path out = fs::absolute(a.out);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  // written beside, then renamed: nothing half-written
  const std::string ext = out.string().ends_with(".gz") ? ".yml.gz" : out.extension().string();
  const std::string tmp = out.string() + ".partial-" + std::to_string(::getpid()) + ext;
  try {
    det.save(tmp);
    fs::rename(tmp, out);
  } catch (const vision::ModelError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(e.what());
  }
  if (!a.quiet)
    std::cout << "  trained on " << X.size() << " samples (" << others << " not a hand; "
              << missed << " views without the hand found); wrote " << a.out << " (" << fs::file_size(out)
              << " bytes)\n";
  return 0;
}

int cmd_eval_detector(const EvalArgs& a, const std::string& default_scenario) {
  if (!a.misses.empty() && fs::exists(a.misses) &&
      !(fs::is_directory(a.misses) && fs::is_empty(a.misses)))
    throw InputError("--misses " + a.misses + ": exists and is not an empty folder");
  const Dataset d = read_dataset(a.dir);
  const std::vector<double> scales = scales_for(d, a.noise_scales);
  const perception::SensorSpec spec =
      load_scenario(a.scenario.empty() ? default_scenario : a.scenario).camera.sensor;
  const std::string model = a.model.empty() ? default_detector_model() : a.model;
  vision::GestureDetector det = [&] {
    try {
      vision::DetectorOptions opt;
      opt.face_W = sim::SceneSpec{}.user_face;  // the scene the samples were drawn in
      return vision::GestureDetector::load(model, opt);
    } catch (const vision::ModelError& e) {
      throw InputError(e.what());
    }
  }();
  if (a.threshold >= 0)
    det.options().confidence_threshold = det.options().pointing_threshold = a.threshold;
  if (a.pointing_threshold >= 0) det.options().pointing_threshold = a.pointing_threshold;
  std::vector<EvalTally> tallies(scales.size());
  json samples = json::array();  // the first scale's reading of each sample
  std::vector<std::pair<std::string, std::string>> misses;  // --misses: their pictures
  for (std::size_t k = 0; k < scales.size(); ++k)
    for (const Labelled& it : d.items) {
      const Images im = sensed_images(d, it, scales[k], spec, "sensor/" + std::to_string(it.index));
      const auto t0 = std::chrono::steady_clock::now();
      const vision::HandDetection det_r =
          det.detect(im.rgb, im.depth, it.cam, det.options(), im.occluders);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      tallies[k].add(it.gesture, det_r, it.truth, secs, it.visible);
      if (k == 0)
        samples.push_back({{"id", it.id},
                           {"shown", vision::gesture_name(it.gesture)},
                           {"detected", vision::gesture_name(det_r.gesture)},
                           {"best", vision::gesture_name(det_r.best)},
                           {"confidence", det_r.confidence},
                           {"visible", it.visible},
                           {"scores", det_r.scores},
                           {"pixels", det_r.pixels}});
      // a pointing hand read as pointing: how far from the target its ray meets the table
      // (none: it meets no table); beyond the robot's radius it is pictured too
      const bool aimed = k == 0 && it.gesture == vision::kPointing &&
                         det_r.gesture == vision::kPointing && it.truth.target;
      const std::optional<double> aim_off = aimed ? aim_error(det_r, it.truth) : std::nullopt;
      if (aimed) samples.back()["pointing_error_m"] = aim_off ? json(*aim_off) : json();
      const bool off_target = aimed && (!aim_off || *aim_off > kTargetRadius);
      if (k == 0 && !a.misses.empty() && (det_r.gesture != it.gesture || off_target)) {
        std::ostringstream cap;
        cap << it.id << ": shown " << vision::gesture_name(it.gesture) << ", read "
            << vision::gesture_name(det_r.gesture) << " (best " << vision::gesture_name(det_r.best)
            << std::fixed << std::setprecision(2) << ", " << det_r.confidence << "), hand "
            << std::setprecision(0) << 100 * it.visible << " % seen, noise scale "
            << std::setprecision(2) << (scales[k] < 0 ? dataset_noise(d) : scales[k]);
        if (off_target && !det_r.has_ray)
          cap << "; no ray (too little finger seen)";
        else if (off_target && aim_off)
          cap << "; its ray meets the table " << std::setprecision(0) << 100 * *aim_off
              << " cm from the target";
        else if (off_target)
          cap << "; its ray meets no table";
        const auto cands = det.observe_candidates(im.rgb, im.depth, it.cam, im.occluders);
        misses.push_back(
            off_target
                ? std::pair{it.id + "_aim.png",
                            aim_picture(im.rgb, im.depth, im.occluders, cands, det_r, it.cam,
                                        *it.truth.target, cap.str())}
                : std::pair{it.id + "_miss.png",
                            miss_picture(im.rgb, im.depth, im.occluders, cands, cap.str())});
      }
    }
  // the figures at the dataset's own noise (or the first scale given), and the sweep
  json j = tallies.front().json();
  j["dataset"] = a.dir;
  j["model"] = model;
  j["confidence_threshold"] = det.options().confidence_threshold;
  j["pointing_threshold"] = det.options().pointing_threshold;
  j["noise_scale"] = scales.front() < 0 ? dataset_noise(d) : scales.front();
  j["samples"] = samples;
  const std::string out = a.json.empty() ? (fs::path(a.dir) / "eval.json").string() : a.json;
  const fs::path op = fs::absolute(out);
  std::vector<std::pair<std::string, std::string>> files;
  std::string sweep_text;
  if (scales.size() > 1) {
    json sweep = json::array();
    std::vector<SweepPoint> points;
    for (std::size_t k = 0; k < scales.size(); ++k) {
      json e = tallies[k].json();
      sweep.push_back({{"noise_scale", scales[k]},
                       {"accuracy", e["accuracy"]},
                       {"per_class", e["per_class"]},
                       {"confusion", e["confusion"]["counts"]}});
      SweepPoint p;
      p.scale = scales[k];
      p.overall = e["accuracy"].get<double>();
      for (int g = 0; g < vision::kGestures; ++g) p.per_class[g] = tallies[k].accuracy(g);
      points.push_back(p);
      std::ostringstream line;
      line << std::fixed << std::setprecision(2) << "  noise " << scales[k] << ": "
           << std::setprecision(1) << 100 * p.overall << " % (";
      for (int g = 0; g < vision::kGestures; ++g)
        line << (g ? " " : "") << vision::gesture_name(g) << " " << 100 * p.per_class[g];
      sweep_text += line.str() + ")\n";
    }
    j["noise_sweep"] = sweep;
    const std::string png = op.stem().string() == "eval" ? "noise_sweep.png"
                                                          : op.stem().string() + "_noise_sweep.png";
    files.push_back({png, noise_sweep_png(points, d.meta.value("split", std::string("?")))});
  }
  files.insert(files.begin(), {op.filename().string(), j.dump(2) + "\n"});
  write_files(op.parent_path().string(), files);
  if (!a.misses.empty()) {
    fs::create_directories(a.misses);
    write_files(a.misses, misses);
  }
  if (!a.quiet) {
    std::cout << "eval-detector " << a.dir << ":\n" << tallies.front().text() << sweep_text;
    std::cout << "  wrote " << out << (files.size() > 1 ? ", " + files[1].first : "") << "\n";
    if (!a.misses.empty())
      std::cout << "  wrote " << misses.size() << " pictures of the misses into " << a.misses
                << "\n";
  }
  return 0;
}

}  // namespace app
