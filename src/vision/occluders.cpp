// The detector's occluders (docs/vision.md, "The detector", step 3): where a body the robot
// knows (its arm, the leg it holds) lies in front of a hand, the hand's pieces either side of
// it are joined across it, and the pixels it hides between them are completed.
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/detector_model.h"

namespace vision::detail {

// (both declared, with what they do, in detector_model.h)
bool hidden_in_front(const cv::Mat& occ, cv::Rect roi, double z_hand, cv::Mat& bridge) {
  if (occ.empty()) return false;
  // in front: kInFront or more nearer than the hand; not behind: less than kInFront farther
  const float near = static_cast<float>(z_hand - kInFront);
  const float far = static_cast<float>(z_hand + kInFront);
  bool any = false;
  for (int r = 0; r < roi.height; ++r) {
    const float* o = occ.ptr<float>(roi.y + r) + roi.x;
    uchar* b = bridge.ptr<uchar>(r);
    for (int c = 0; c < roi.width; ++c) {
      b[c] = o[c] > 0.0f && o[c] < far ? (o[c] < near ? 255 : 128) : 0;
      any = any || b[c] == 255;
    }
  }
  if (!any) return false;
  // The parts of the occluder not behind the hand that lie somewhere in front of it hide it
  // wherever they are: a round body (the leg, 2 cm in radius) is seen at its outline at its
  // axis's depth, which may be no nearer than a hand just behind it, and the hand's pieces
  // either side of it are joined across it only if its outline is in the bridge
  thread_local cv::Mat labels, seen;
  thread_local std::vector<uchar> front;
  cv::compare(bridge, 0, seen, cv::CMP_GT);
  const int n = parts_of(seen, labels);
  front.assign(static_cast<std::size_t>(n), 0);
  for (int r = 0; r < roi.height; ++r) {
    const uchar* b = bridge.ptr<uchar>(r);
    const int* l = labels.ptr<int>(r);
    for (int c = 0; c < roi.width; ++c)
      if (b[c] == 255) front[static_cast<std::size_t>(l[c])] = 1;
  }
  for (int r = 0; r < roi.height; ++r) {
    uchar* b = bridge.ptr<uchar>(r);
    const int* l = labels.ptr<int>(r);
    for (int c = 0; c < roi.width; ++c) b[c] = front[static_cast<std::size_t>(l[c])] && b[c] ? 255 : 0;
  }
  // within the view (the buffer round it holds an earlier candidate's pixels)
  dilate_in(bridge, bridge, cv::Mat::ones(5, 5, CV_8U));
  return true;
}

int join_across_occluders(const cv::Mat& occ, int step, double fx, const cv::Mat& z,
                          cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids, int n,
                          std::vector<uchar>& hidden, JoinScratch& js) {
  hidden.assign(static_cast<std::size_t>(std::max(n, 0)), 0);
  if (occ.empty() || n < 2) return 0;
  // the occluders at the parts' resolution, grown by 2 of its pixels (the depth cut's margin
  // round what was blanked, and the missing depth at its edges), in connected parts
  cv::Mat& occ_s = js.occ;
  occ_s.create(labels.size(), CV_32FC1);
  js.seen.create(labels.size(), CV_8UC1);
  int any = 0;
  for (int r = 0; r < occ_s.rows; ++r) {
    const float* o = occ.ptr<float>(std::min(r * step, occ.rows - 1));
    float* d = occ_s.ptr<float>(r);
    uchar* m = js.seen.ptr<uchar>(r);
    for (int c = 0; c < occ_s.cols; ++c) {
      d[c] = o[std::min(c * step, occ.cols - 1)];
      m[c] = d[c] > 0.0f ? 255 : 0;
      any += m[c] != 0;
    }
  }
  if (any == 0) return 0;
  cv::dilate(js.seen, js.grown, js.k5);
  cv::Mat& occ_labels = js.labels;
  parts_of(js.grown, occ_labels);
  auto median = [](std::vector<float>& v) {
    if (v.empty()) return 0.0f;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  // each part's median depth, the occluder parts it touches and, for each, the occluder's
  // nearest depth where it touches (its pixels within 4 of the part's that lie in its grown
  // margin). Not the occluder's median: the leg Robin holds slants away from the camera, and
  // its median depth says little of its depth in front of the hand. Not its depth at the
  // outline either: there a round body (the leg, 2 cm in radius) is seen at its axis's
  // depth, and a hand just behind it lies no farther than that
  // (VisionOccluders.AHandJustBehindTheLegItsPiecesAreOneCandidate)
  std::vector<float> part_z(static_cast<std::size_t>(n), 0.0f);
  std::vector<std::vector<int>> touches(static_cast<std::size_t>(n));
  std::vector<std::vector<float>> touch_z(static_cast<std::size_t>(n));
  std::vector<float> zs;
  for (int l = 1; l < n; ++l) {
    const cv::Rect box = part_box(stats, l);
    zs.clear();
    std::vector<int>& t = touches[static_cast<std::size_t>(l)];
    std::vector<float>& tz = touch_z[static_cast<std::size_t>(l)];  // 0: none found
    for (int r = box.y; r < box.y + box.height; ++r)
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (labels.at<int>(r, c) != l) continue;
        zs.push_back(z.at<float>(r, c));
        const int k = occ_labels.at<int>(r, c);
        if (k == 0) continue;
        auto it = std::find(t.begin(), t.end(), k);
        if (it == t.end()) {
          t.push_back(k);
          tz.push_back(0.0f);
          it = t.end() - 1;
        }
        float& nearest = tz[static_cast<std::size_t>(it - t.begin())];
        for (int rr = std::max(r - 4, 0); rr <= std::min(r + 4, occ_s.rows - 1); ++rr)
          for (int cc = std::max(c - 4, 0); cc <= std::min(c + 4, occ_s.cols - 1); ++cc) {
            const float d = occ_s.at<float>(rr, cc);
            if (d > 0.0f && occ_labels.at<int>(rr, cc) == k && (nearest == 0.0f || d < nearest))
              nearest = d;
          }
      }
    part_z[static_cast<std::size_t>(l)] = median(zs);
  }
  // parts behind the same occluder, near each other in depth and within a hand's extent, joined
  PartUnion& u = js.parts;
  u.reset(stats, n);
  std::vector<int> behind;  // the parts that touch an occluder in front of them
  auto in_front = [&](int l, std::size_t i) {
    const float o = touch_z[static_cast<std::size_t>(l)][i];
    return o > 0.0f && o < part_z[static_cast<std::size_t>(l)] - kInFront;
  };
  for (int l = 1; l < n; ++l)
    for (std::size_t i = 0; i < touches[static_cast<std::size_t>(l)].size(); ++i)
      if (in_front(l, i) && !hidden[static_cast<std::size_t>(l)]) {
        hidden[static_cast<std::size_t>(l)] = 1;
        behind.push_back(l);
      }
  for (std::size_t i = 0; i < behind.size(); ++i)
    for (std::size_t j = i + 1; j < behind.size(); ++j) {
      const int a = behind[i], b = behind[j];
      const auto& ta = touches[static_cast<std::size_t>(a)];
      const auto& tb = touches[static_cast<std::size_t>(b)];
      const float za = part_z[static_cast<std::size_t>(a)], zb = part_z[static_cast<std::size_t>(b)];
      if (std::abs(za - zb) > 0.12f) continue;  // (both touch an occluder: they are `behind`)
      bool shared = false;
      for (std::size_t ia = 0; ia < ta.size(); ++ia) {
        const auto ib = std::find(tb.begin(), tb.end(), ta[ia]);
        if (ib != tb.end() && in_front(a, ia) && in_front(b, static_cast<std::size_t>(ib - tb.begin())))
          shared = true;
      }
      if (!shared) continue;
      const int ra = u.find(a), rb = u.find(b);
      if (ra == rb) continue;
      const cv::Rect ub = u.united(ra, rb);
      const double extent = std::max(ub.width, ub.height) * step * static_cast<double>(std::max(za, zb)) / fx;
      if (extent <= 0.3) u.join(ra, rb);
    }
  // the joined parts' labels, areas, boxes and centroids (a joined part is partly hidden)
  u.apply(labels, stats, centroids, hidden);
  return u.joined;
}

int complete_hidden(cv::Mat& mask_box, cv::Mat& hidden_box, const cv::Mat& z_box, cv::Mat& zf_box) {
  // only within the hand's own box: a line beyond it has no hand pixel, and the pixels of a
  // line beyond the hand's first and last are never completed
  const cv::Rect in = cv::boundingRect(mask_box);
  if (in.empty()) return 0;
  cv::Mat mask = mask_box(in), hidden = hidden_box(in), zf = zf_box(in);
  const cv::Mat z = z_box(in);
  const int rows = mask.rows, cols = mask.cols;
  // one line (a column when `down`): i along it
  auto line = [&](int n, int count, bool down) {
    auto m = [&](int i) -> uchar { return down ? mask.at<uchar>(i, n) : mask.at<uchar>(n, i); };
    auto h = [&](int i) -> uchar& { return down ? hidden.at<uchar>(i, n) : hidden.at<uchar>(n, i); };
    auto d = [&](int i) -> float { return down ? z.at<float>(i, n) : z.at<float>(n, i); };
    auto f = [&](int i) -> float& { return down ? zf.at<float>(i, n) : zf.at<float>(n, i); };
    int last = -1;  // the last hand pixel
    bool run_ok = true, run_hidden = false;
    for (int i = 0; i < count; ++i) {
      if (m(i)) {
        if (last >= 0 && i > last + 1 && run_ok && run_hidden) {
          const float a = d(last), b = d(i);
          for (int j = last + 1; j < i; ++j) {
            const float t = static_cast<float>(j - last) / static_cast<float>(i - last);
            f(j) = a + t * (b - a);
            h(j) = 128;
          }
        }
        last = i;
        run_ok = true;
        run_hidden = false;
        continue;
      }
      if (h(i)) run_hidden = true;
      else if (d(i) > 0.0f) run_ok = false;
    }
  };
  for (int c = 0; c < cols; ++c) line(c, rows, true);
  for (int r = 0; r < rows; ++r) line(r, cols, false);
  int added = 0;
  for (int r = 0; r < rows; ++r) {
    uchar* mr = mask.ptr<uchar>(r);
    const uchar* hr = hidden.ptr<uchar>(r);
    for (int c = 0; c < cols; ++c)
      if (hr[c] == 128 && !mr[c]) mr[c] = 255, ++added;
  }
  return added;
}

}  // namespace vision::detail
