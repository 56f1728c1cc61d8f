#include "vision/gesture_detector.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "vision/detector_model.h"

namespace vision {
using namespace detail;
namespace {

using Eigen::Vector3d;

// the most 3D points a hand is described by (a hand near the camera is subsampled)
constexpr double kMaxPoints = 5000.0;

// the depth in metres: the image itself when it is CV_32FC1, else converted into `buf`
cv::Mat depth_in_metres(const cv::Mat& depth, cv::Mat& buf) {
  if (depth.type() == CV_32FC1) return depth;
  if (depth.type() == CV_16UC1) {
    depth.convertTo(buf, CV_32FC1, 0.001);
    return buf;
  }
  throw std::invalid_argument("vision: depth must be CV_32FC1 (m) or CV_16UC1 (mm)");
}

void check_images(const cv::Mat& bgr, const cv::Mat& depth) {
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument("vision: the colour image must be CV_8UC3");
  if (depth.size() != bgr.size())
    throw std::invalid_argument("vision: the colour and depth images differ in size");
}

// the skin blobs looked at as hands, the nearest first; a candidate whose best gesture
// has this share of the votes ends the search
constexpr int kCandidates = 3;
constexpr double kSure = 0.7;
struct Candidate {
  int label;     // in the half-resolution labels
  cv::Rect box;  // half-resolution pixels
  double z;      // the depth the hand is looked for at (m): the nearest is looked at first
  // the hand is the nearest part of the blob (it is joined to an arm or the body): only its
  // pixels nearer than z say which full-resolution part is the hand
  bool nearest_part = false;
  // the hand was seen in pieces its own depth jumps split (join_split_pieces): every
  // full-resolution part its pixels fall in is the hand's
  bool split = false;
  // under a hand's least area, in one piece and not hidden: a palm seen edge and end on, or a
  // finger split from its palm; looked at after the candidates of a hand's size
  bool small = false;
};

// a finger seen whole is at most this large (m^2): 2 cm by 10 cm
constexpr double kFingerArea = 0.002;
// the candidates are told apart at 1/kHalf of the resolution
constexpr int kHalf = 2;
// a blob larger than this (m^2) is not a hand alone: a skin-coloured sleeve or shirt is in it
constexpr double kLargerThanHand = 0.05;
// the user's chest reaches this far in front of the face (m): skin there is the body's
constexpr double kBodyFront = 0.10;

}  // namespace

struct GestureDetector::Scratch {
  std::mutex busy;
  // full-frame images, reallocated only when the frame size changes
  cv::Mat z_mm, mask;
  PixelSteps steps;  // where the skin and the depth-jump cut are written
  // the candidates, told apart at half the resolution
  cv::Mat z_half, cut_half, labels;
  // the chosen one's box at full resolution
  cv::Mat skin_box, cut_box, box_labels, box_stats, box_centroids;
  std::vector<int> votes;
  cv::Mat z;  // the depth in metres: the caller's image or z_mm converted
  // the known occluders' depth in metres (empty: none given), and the candidate's box's
  // pixels they hide (grown by the depth cut's margin) and the cut and hand joined across them
  cv::Mat occ, occ_mm, bridge, joined;
  // the depth with the hidden pixels completed: a copy of z made the first time a frame needs
  // it (z_fill_ready), the last candidate's completions undone before the next (fill_roi)
  cv::Mat z_fill;
  bool z_fill_ready = false;
  cv::Rect fill_roi;
  // hand-sized ones (the candidate's neighbourhood, the hand's box)
  cv::Mat seed, grown, near, hand, hand_labels, outline, dt;
  cv::Mat grow[11];  // what the box's images are views of
  cv::Mat stats, centroids, hand_stats, hand_centroids;
  const cv::Mat k7 = cv::Mat::ones(7, 7, CV_8U), k11 = cv::Mat::ones(11, 11, CV_8U);
  std::vector<Candidate> cands;  // in rank order
  bool body = false;             // body_half has pixels
  cv::Rect last_roi;             // where the mask was last written
  cv::Mat body_half;  // half-resolution pixels of the user's body (a blob larger than a hand)
  std::vector<float> zs;
  std::vector<uchar> hidden;  // by half-resolution label: partly hidden by a known occluder
  JoinScratch join;
  std::vector<uchar> split;  // by half-resolution label: pieces of a hand joined
  SplitScratch split_join;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Point> hull;
  std::vector<Vector3d> palm_pts, finger_pts;
  HandObservation obs;
  // detect(): the best candidate so far while the next is looked at (its mask in its box)
  HandObservation kept;
  cv::Mat kept_mask;
  cv::Rect kept_roi;
};

GestureDetector::GestureDetector(DetectorOptions options)
    : options_(options), scratch_(std::make_unique<Scratch>()) {}
GestureDetector::~GestureDetector() = default;
GestureDetector::GestureDetector(GestureDetector&&) noexcept = default;
GestureDetector& GestureDetector::operator=(GestureDetector&&) noexcept = default;

// runs f on the detector's scratch, or on a fresh one while another thread holds it (or the
// detector was moved from)
template <typename Scratch, typename F>
auto with_scratch(Scratch* own, F&& f) {
  std::unique_lock<std::mutex> lock;
  if (own) lock = std::unique_lock<std::mutex>(own->busy, std::try_to_lock);
  if (own && lock.owns_lock()) return f(*own);
  Scratch mine;
  return f(mine);
}

HandObservation GestureDetector::observe(const cv::Mat& bgr, const cv::Mat& depth,
                                         const PinholeCamera& cam) const {
  return observe(bgr, depth, cam, options_);
}

HandObservation GestureDetector::observe(const cv::Mat& bgr, const cv::Mat& depth,
                                         const PinholeCamera& cam,
                                         const DetectorOptions& opt) const {
  return with_scratch(scratch_.get(), [&](Scratch& s) {
    observe_into(s, bgr, depth, cam, opt);
    HandObservation out = s.obs;
    out.mask = s.obs.mask.clone();  // the caller's own, not a view of the scratch
    return out;
  });
}

std::vector<HandObservation> GestureDetector::observe_candidates(const cv::Mat& bgr,
                                                                const cv::Mat& depth,
                                                                const PinholeCamera& cam,
                                                                const cv::Mat& occluders) const {
  return with_scratch(scratch_.get(), [&](Scratch& s) {
    std::vector<HandObservation> out;
    find_candidates(s, bgr, depth, cam, options_, occluders);
    for (int k = 0; k < static_cast<int>(s.cands.size()); ++k)
      if (segment(s, k, bgr, cam, options_)) {
        out.push_back(s.obs);
        out.back().mask = s.obs.mask.clone();
      }
    return out;
  });
}

void GestureDetector::observe_into(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth,
                                   const PinholeCamera& cam, const DetectorOptions& opt) const {
  find_candidates(s, bgr, depth, cam, opt);
  segment(s, 0, bgr, cam, opt);
}

void GestureDetector::find_candidates(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth_in,
                                      const PinholeCamera& cam, const DetectorOptions& opt,
                                      const cv::Mat& occluders) {
  check_images(bgr, depth_in);
  s.z = depth_in_metres(depth_in, s.z_mm);
  s.occ = cv::Mat();
  if (!occluders.empty()) {
    if (occluders.size() != bgr.size())
      throw std::invalid_argument("vision: the occluders' depth and the colour image differ in size");
    s.occ = depth_in_metres(occluders, s.occ_mm);
  }
  s.z_fill_ready = false;
  s.fill_roi = cv::Rect();
  const cv::Mat& z = s.z;
  s.mask.create(bgr.size(), CV_8UC1);
  s.mask.setTo(0);
  s.obs.mask = s.mask;
  s.last_roi = cv::Rect();
  s.cands.clear();

  // The candidates are told apart at half the resolution: every other pixel of every other
  // row (nearest sampling, so no colour or depth is blended across an edge) is tested for
  // skin and for a depth jump (over the full-resolution pixels around it), and its depth is
  // kept. What a half-resolution pixel says is exactly what the full-resolution one it
  // samples says; the skin test and the connected components of the whole frame see a
  // quarter of the pixels. The chosen candidate is then found again at full resolution in
  // its box.
  const cv::Size half((bgr.cols + kHalf - 1) / kHalf, (bgr.rows + kHalf - 1) / kHalf);
  s.z_half.create(half, CV_32FC1);
  s.cut_half.create(half, CV_8UC1);
  s.steps.cut = &s.cut_half;
  s.steps.skin = nullptr;
  s.steps.z = &s.z_half;
  // the colour as the skin test takes it: balanced on what the robot knows is its workspace
  white_balance(bgr, z, s.occ, s.steps);
  skin_and_cut(bgr, z, opt.max_depth_m, cv::Rect(0, 0, z.cols, z.rows), kHalf, s.steps);
  const cv::Mat& zh = s.z_half;

  // candidates: skin blobs of a hand's metric size, held above the table, the nearest first
  // (areas in full-resolution pixels: each half-resolution pixel stands for kHalf^2)
  const Toward toward = toward_user(cam, opt);
  cv::Mat& labels = s.labels;
  const int n = parts_of(s.cut_half, labels, s.stats, s.centroids);
  // a hand seen in pieces either side of what Robin knows lies in front of it is one candidate
  join_across_occluders(s.occ, kHalf, cam.fx, zh, labels, s.stats, s.centroids, n, s.hidden,
                        s.join);
  // a hand seen edge on, split into pieces by its own depth jumps, is one candidate
  join_split_pieces(zh, kHalf, cam.fx, cam.fy, labels, s.stats, s.centroids, n, s.split,
                    s.split_join);
  s.body_half.create(half, CV_8UC1);
  s.body_half.setTo(0);
  s.body = false;
  for (int l = 1; l < n; ++l) {
    const int area = s.stats.at<int>(l, cv::CC_STAT_AREA) * kHalf * kHalf;
    if (area < opt.min_hand_pixels / 2) continue;
    std::vector<float>& zs = s.zs;
    zs.clear();
    const cv::Rect box = part_box(s.stats, l);
    for (int r = box.y; r < box.y + box.height; ++r)
      for (int c = box.x; c < box.x + box.width; ++c)
        if (labels.at<int>(r, c) == l) zs.push_back(zh.at<float>(r, c));
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    double zm = zs[zs.size() / 2];
    const double m2 = area * (zm / cam.fx) * (zm / cam.fy);  // metric area
    // the hand is the nearest of a blob: where the forearm is joined to it (a skin-like sleeve,
    // a bare arm) the blob's median depth is the arm's, and the hand is looked for around its
    // nearest depths, as in a blob larger than a hand (below)
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 100, zs.begin() + zs.size() / 2);
    bool nearest_part = zs[zs.size() / 100] + 0.09 < zm;
    zm = std::min(zm, zs[zs.size() / 100] + 0.09);
    // half a hand's least area: what a hand shows where its depth jumps split it into pieces
    // (whose cut edges are not counted), or where a palm held low is seen both edge on and end
    // on (the forearm towards the camera); a part that small in one piece may also be a finger
    // its depth jump split from the palm, and is looked at after the parts of a hand's size.
    // A third of it where a known occluder in front hides part of the hand (a palm seen edge
    // on behind the leg Robin holds: 0.00052 m^2), looked at after the parts of a hand's size
    // too where under half of it
    // (VisionHandParts.AHandMostlyHiddenByAKnownOccluderIsACandidateFromAThirdOfAHand)
    const std::size_t li = static_cast<std::size_t>(l);
    if (m2 < (s.hidden[li] ? kLeastHand / 3 : 0.5 * kLeastHand)) continue;
    const bool small = m2 < (s.hidden[li] || s.split[li] ? 0.5 * kLeastHand : kLeastHand);
    // the blob's centroid in full-resolution pixels (half-resolution pixel i samples 2i)
    double cu = kHalf * s.centroids.at<double>(l, 0), cv_ = kHalf * s.centroids.at<double>(l, 1);
    if (m2 > kLargerThanHand) {
      // larger than a hand: the user's body, or a skin-coloured sleeve (or shirt) that joins
      // the hand to the arm and the chest. Its pixels at the user's body (less than
      // kBodyFront in front of the face, along the floor) are not the hand: they are left
      // out of the hand, and the hand is looked for around the nearest depths of the rest
      // (its nearest 1 %, then the hand window of 12 cm either side from 3 cm before it)
      zs.clear();
      double su = 0, sv = 0;
      for (int r = box.y; r < box.y + box.height; ++r)
        for (int c = box.x; c < box.x + box.width; ++c) {
          if (labels.at<int>(r, c) != l) continue;
          const float zp = zh.at<float>(r, c);
          if (toward.known && toward.ahead(kHalf * c, kHalf * r, zp) > toward.face - kBodyFront) {
            s.body_half.at<uchar>(r, c) = 255;
            s.body = true;
            continue;
          }
          zs.push_back(zp);
          su += c;
          sv += r;
        }
      if (zs.size() * kHalf * kHalf < static_cast<std::size_t>(opt.min_hand_pixels)) continue;
      std::nth_element(zs.begin(), zs.begin() + zs.size() / 100, zs.end());
      zm = zs[zs.size() / 100] + 0.09;
      nearest_part = true;
      cu = kHalf * su / static_cast<double>(zs.size());
      cv_ = kHalf * sv / static_cast<double>(zs.size());
    }
    const Vector3d p = cam.unproject(cu, cv_, zm);
    if (p.z() < opt.table_height + opt.min_hand_height_m) continue;
    if (opt.face_W && (p - *opt.face_W).norm() < opt.face_radius_m) continue;
    s.cands.push_back({l, box, zm, nearest_part, s.split[li] != 0, small});
  }
  // the nearest first, the small ones after the others; the detector looks at the first
  // kCandidates
  std::stable_sort(s.cands.begin(), s.cands.end(), [](const Candidate& a, const Candidate& b) {
    return a.small != b.small ? b.small : a.z < b.z;
  });
  if (s.cands.size() > static_cast<std::size_t>(kCandidates)) s.cands.resize(kCandidates);
}

bool GestureDetector::segment(Scratch& s, int k, const cv::Mat& bgr, const PinholeCamera& cam,
                              const DetectorOptions& opt) {
  HandObservation& obs = s.obs;
  obs.found = false;
  obs.box = cv::Rect();
  obs.pixels = 0;
  obs.points_W.clear();
  obs.centroid_W = Vector3d::Zero();
  obs.features.clear();
  obs.completed = 0;
  s.mask(s.last_roi).setTo(0);  // the candidate looked at before
  s.last_roi = cv::Rect();
  if (s.fill_roi.area() > 0) {  // its completed depths, undone
    s.z(s.fill_roi).copyTo(s.z_fill(s.fill_roi));
    s.fill_roi = cv::Rect();
  }
  if (k >= static_cast<int>(s.cands.size())) return false;
  const cv::Mat& z = s.z;
  const cv::Mat& labels = s.labels;
  const int best = s.cands[k].label;
  const cv::Rect best_box = s.cands[k].box;
  const double best_z = s.cands[k].z;
  const bool nearest_part = s.cands[k].nearest_part;
  const bool split = s.cands[k].split;

  // the hand: skin pixels near the chosen blob (7x7), within 12 cm of its depth. The blob is
  // found again at full resolution (the same skin and depth-jump cut, the full-resolution
  // component that most overlaps the candidate), so that thin parts the coarser cut lost or
  // split off, such as a pointing finger, are in it again. It is looked for in the
  // candidate's box grown by a finger's length (8 cm at the candidate's depth), where all
  // of the hand lies, so the rest of the frame is not looked at.
  const int pad = 3 + static_cast<int>(std::ceil(0.08 * cam.fx / std::max(best_z, 0.1)));
  const cv::Rect roi =
      grown_rect(cv::Rect(best_box.x * kHalf, best_box.y * kHalf, best_box.width * kHalf,
                          best_box.height * kHalf),
                 pad, bgr.size());
  const cv::Mat z_roi = z(roi);
  // the box's images: views of frame-sized buffers, so that candidates of any size allocate
  // nothing after the first frame
  const cv::Size rs = roi.size();
  view_of(s.grow[0], s.skin_box, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[1], s.cut_box, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[2], s.box_labels, rs, bgr.size(), CV_32SC1);
  view_of(s.grow[3], s.seed, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[4], s.grown, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[5], s.near, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[6], s.hand, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[7], s.hand_labels, rs, bgr.size(), CV_32SC1);
  view_of(s.grow[8], s.dt, grown_rect(roi, 2, bgr.size()).size(), bgr.size(), CV_32FC1);
  view_of(s.grow[9], s.bridge, rs, bgr.size(), CV_8UC1);
  view_of(s.grow[10], s.joined, rs, bgr.size(), CV_8UC1);
  s.steps.cut = &s.cut_box;
  s.steps.skin = &s.skin_box;
  s.steps.z = nullptr;
  skin_and_cut(bgr, z, opt.max_depth_m, roi, 1, s.steps);
  if (s.body)  // not the user's body, as the half-resolution pixels said
    for (int r = 0; r < roi.height; ++r) {
      uchar* m = s.skin_box.ptr<uchar>(r);
      uchar* cut = s.cut_box.ptr<uchar>(r);
      const uchar* b = s.body_half.ptr<uchar>((roi.y + r) / kHalf);
      for (int c = 0; c < roi.width; ++c)
        if (b[(roi.x + c) / kHalf]) m[c] = cut[c] = 0;
    }
  // the robot's own bodies in front of the candidate (its arm, the leg it holds), as it knows
  // them, grown by 2 pixels (over the depth cut's margin round what was blanked): the hand's
  // pieces on either side of one are joined across it
  const bool bridged = hidden_in_front(s.occ, roi, best_z, s.bridge);
  if (bridged) cv::bitwise_or(s.cut_box, s.bridge, s.joined);
  const int nb =
      parts_of(bridged ? s.joined : s.cut_box, s.box_labels, s.box_stats, s.box_centroids);
  // the votes of the candidate's half-resolution pixels for the full-resolution components
  std::vector<int>& votes = s.votes;
  votes.assign(static_cast<std::size_t>(nb), 0);
  for (int r = best_box.y; r < best_box.y + best_box.height; ++r)
    for (int c = best_box.x; c < best_box.x + best_box.width; ++c) {
      if (labels.at<int>(r, c) != best) continue;
      if (nearest_part && s.z_half.at<float>(r, c) > best_z) continue;
      const int fr = r * kHalf - roi.y, fc = c * kHalf - roi.x;
      if (fr >= 0 && fc >= 0 && fr < roi.height && fc < roi.width)
        ++votes[static_cast<std::size_t>(s.box_labels.at<int>(fr, fc))];
    }
  votes[0] = 0;
  const int blob = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  if (votes[static_cast<std::size_t>(blob)] == 0) return false;
  cv::compare(s.box_labels, blob, s.seed, cv::CMP_EQ);
  if (split) add_voted(s.box_labels, votes, s.seed);  // every piece of the hand
  if (bridged) cv::bitwise_and(s.seed, s.cut_box, s.seed);  // the hand's own pixels
  dilate_in(s.seed, s.grown, s.k7);
  // a finger held out in front of the palm is cut from it by the depth jump where it leaves
  // the palm (a gap of a few pixels): the parts of a finger's size within 5 pixels of the
  // blob are the hand's too
  dilate_in(s.seed, s.near, s.k11);
  if (add_fingers(s.box_labels, s.box_stats, blob, s.near,
                  kFingerArea * (cam.fx / best_z) * (cam.fy / best_z), s.seed, s.votes))
    dilate_in(s.seed, s.grown, s.k7);
  cv::inRange(z_roi, best_z - 0.12, best_z + 0.12, s.near);
  cv::bitwise_and(s.skin_box, s.near, s.hand);
  cv::bitwise_and(s.hand, s.grown, s.hand);
  // keep the largest connected part (of hand pixels, joined across what hides them)
  if (bridged) cv::bitwise_or(s.hand, s.bridge, s.joined);
  const int m =
      parts_of(bridged ? s.joined : s.hand, s.hand_labels, s.hand_stats, s.hand_centroids);
  std::vector<int>& area = s.votes;
  area.assign(static_cast<std::size_t>(m), 0);
  if (bridged) {
    for (int r = 0; r < roi.height; ++r) {
      const uchar* h = s.hand.ptr<uchar>(r);
      const int* l = s.hand_labels.ptr<int>(r);
      for (int c = 0; c < roi.width; ++c)
        if (h[c]) ++area[static_cast<std::size_t>(l[c])];
    }
  } else {
    for (int l = 1; l < m; ++l) area[static_cast<std::size_t>(l)] = s.hand_stats.at<int>(l, cv::CC_STAT_AREA);
  }
  int big = -1, big_area = 0;
  for (int l = 1; l < m; ++l)
    if (area[static_cast<std::size_t>(l)] > big_area) {
      big_area = area[static_cast<std::size_t>(l)];
      big = l;
    }
  if (big < 0 || big_area < opt.min_hand_pixels) return false;
  s.last_roi = roi;
  cv::Mat mask_roi = s.mask(roi);
  cv::compare(s.hand_labels, big, mask_roi, cv::CMP_EQ);
  const cv::Mat* zh = &z;  // the depth the hand is read from
  if (bridged) {
    // the pixels the occluder hides between the hand's pixels are completed
    cv::bitwise_and(mask_roi, s.bridge, s.joined);
    cv::bitwise_and(mask_roi, s.hand, mask_roi);
    if (!s.z_fill_ready) s.z.copyTo(s.z_fill), s.z_fill_ready = true;
    cv::Mat zf = s.z_fill(roi);
    obs.completed = complete_hidden(mask_roi, s.joined, z_roi, zf);
    if (obs.completed > 0) zh = &s.z_fill, s.fill_roi = roi;
    // the hand's box and pixels, completed
    int x0 = roi.width, y0 = roi.height, x1 = -1, y1 = -1;
    obs.pixels = 0;
    for (int r = 0; r < roi.height; ++r) {
      const uchar* mr = mask_roi.ptr<uchar>(r);
      for (int c = 0; c < roi.width; ++c)
        if (mr[c]) {
          ++obs.pixels;
          x0 = std::min(x0, c), y0 = std::min(y0, r), x1 = std::max(x1, c), y1 = std::max(y1, r);
        }
    }
    obs.box = cv::Rect(roi.x + x0, roi.y + y0, x1 - x0 + 1, y1 - y0 + 1);
  } else {
    obs.box = cv::Rect(roi.x + s.hand_stats.at<int>(big, cv::CC_STAT_LEFT),
                       roi.y + s.hand_stats.at<int>(big, cv::CC_STAT_TOP),
                       s.hand_stats.at<int>(big, cv::CC_STAT_WIDTH),
                       s.hand_stats.at<int>(big, cv::CC_STAT_HEIGHT));
    obs.pixels = big_area;
  }
  obs.found = true;

  // 3D points (world): every pixel's, or every k-th row and column's for a hand near the
  // camera (at most about kMaxPoints)
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(big_area / kMaxPoints))));
  obs.points_W.reserve(static_cast<std::size_t>(big_area / (step * step) + 1));
  Vector3d sum = Vector3d::Zero();
  for (int r = obs.box.y; r < obs.box.y + obs.box.height; r += step)
    for (int c = obs.box.x; c < obs.box.x + obs.box.width; c += step)
      if (obs.mask.at<uchar>(r, c)) {
        const Vector3d p = cam.unproject(c, r, zh->at<float>(r, c));
        obs.points_W.push_back(p);
        sum += p;
      }
  if (obs.points_W.size() < 8) {
    obs.found = false;
    return false;
  }
  obs.centroid_W = sum / static_cast<double>(obs.points_W.size());
  cut_at_wrist(obs, *zh, cam, opt.face_W);

  hand_features(obs, *zh, cam, best_z, opt, s.contours, s.hull, s.outline, s.dt, s.occ);
  return true;
}


HandDetection GestureDetector::detect(const cv::Mat& bgr, const cv::Mat& depth,
                                      const PinholeCamera& cam) const {
  return detect(bgr, depth, cam, options_);
}

HandDetection GestureDetector::detect(const cv::Mat& bgr, const cv::Mat& depth,
                                      const PinholeCamera& cam, const DetectorOptions& opt,
                                      const cv::Mat& occluders) const {
  return with_scratch(scratch_.get(),
                      [&](Scratch& s) { return detect_with(s, bgr, depth, cam, opt, occluders); });
}

HandDetection GestureDetector::detect_with(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth,
                                           const PinholeCamera& cam, const DetectorOptions& opt,
                                           const cv::Mat& occluders) const {
  HandDetection det;
  find_candidates(s, bgr, depth, cam, opt, occluders);
  // each candidate in turn, the nearest first, segmented and classified: one that most of the
  // forest's trees call "not a hand" (a sleeve, a leg, the body) is passed over, and the hand
  // is the one whose best gesture has the largest share of the votes for a gesture; one that
  // is sure enough ends the search
  int chosen = -1;
  bool aside = false;  // the chosen one's observation is s.kept, not s.obs
  std::array<double, kGestures> scores{};
  double chosen_conf = -1;
  for (int k = 0; k < static_cast<int>(s.cands.size()); ++k) {
    if (!segment(s, k, bgr, cam, opt)) continue;
    if (!trained()) {
      chosen = k;
      break;
    }
    if (!classify(s.obs, scores)) continue;  // not a hand
    const double conf = *std::max_element(scores.begin(), scores.end());
    if (conf > chosen_conf) {
      chosen = k;
      chosen_conf = conf;
      det.scores = scores;
      aside = conf < kSure && k + 1 < static_cast<int>(s.cands.size());
      if (aside) {
        // the next candidate is looked at: this one is kept aside, not segmented again
        std::swap(s.kept, s.obs);
        s.obs.mask = s.mask;
        s.kept_roi = s.last_roi;
        s.mask(s.last_roi).copyTo(s.kept_mask);
      }
    }
    if (conf >= kSure) break;
  }
  if (chosen < 0) return det;
  if (aside) {  // the one kept aside
    s.mask(s.last_roi).setTo(0);
    s.kept_mask.copyTo(s.mask(s.kept_roi));
    s.last_roi = s.kept_roi;
    std::swap(s.kept, s.obs);
  }
  const HandObservation& obs = s.obs;
  det.hand_found = true;
  det.box = obs.box;
  det.pixels = obs.pixels;
  const Frame3 f = view_frame(obs.centroid_W, cam);
  if (trained()) {
    det.best = static_cast<int>(std::max_element(det.scores.begin(), det.scores.end()) -
                                det.scores.begin());
    det.confidence = det.scores[det.best];
    const double threshold =
        det.best == kPointing ? opt.pointing_threshold : opt.confidence_threshold;
    det.gesture = det.confidence >= threshold ? det.best : kNone;
  }
  // the palm: the centroid of the hand's points (with the pointing finger left out), half a
  // palm's thickness behind the visible surface
  std::vector<Vector3d>& palm_pts = s.palm_pts;
  palm_pts.clear();
  // a first guess of the palm centre: the point of the mask deepest inside (the features'
  // distance transform)
  const Vector3d core = obs.core_W;
  Vector3d sum = Vector3d::Zero();
  for (const Vector3d& p : obs.points_W)
    if ((p - core).norm() < 0.045) {
      palm_pts.push_back(p);
      sum += p;
    }
  const Vector3d palm_surface =
      palm_pts.empty() ? obs.centroid_W : Vector3d(sum / static_cast<double>(palm_pts.size()));
  det.palm_W = palm_surface + 0.012 * f.v;
  if (det.best == kPointing) {
    if (const auto ray = pointing_ray(obs.points_W, core, f, cam.X_WC.translation(), s.finger_pts)) {
      det.has_ray = true;
      det.ray_dir_W = ray->dir_W;
      det.ray_origin_W = ray->origin_W;
      det.table_point_W = intersect_plane_z(det.ray_origin_W, det.ray_dir_W, opt.table_height);
    }
  }
  return det;
}

}  // namespace vision
