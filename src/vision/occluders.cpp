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
  const float lim = static_cast<float>(z_hand - kInFront);
  bool any = false;
  for (int r = 0; r < roi.height; ++r) {
    const float* o = occ.ptr<float>(roi.y + r) + roi.x;
    uchar* b = bridge.ptr<uchar>(r);
    for (int c = 0; c < roi.width; ++c) {
      b[c] = o[c] > 0.0f && o[c] < lim ? 255 : 0;
      any = any || b[c];
    }
  }
  // within the view (the buffer round it holds an earlier candidate's pixels)
  if (any) dilate_in(bridge, bridge, cv::Mat::ones(5, 5, CV_8U));
  return any;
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
  const int no = cv::connectedComponents(js.grown, occ_labels, 8, CV_32S);
  // each occluder part's median depth
  std::vector<std::vector<float>> oz(static_cast<std::size_t>(no));
  for (int r = 0; r < occ_s.rows; ++r)
    for (int c = 0; c < occ_s.cols; ++c)
      if (occ_s.at<float>(r, c) > 0.0f)
        oz[static_cast<std::size_t>(occ_labels.at<int>(r, c))].push_back(occ_s.at<float>(r, c));
  auto median = [](std::vector<float>& v) {
    if (v.empty()) return 0.0f;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::vector<float> occ_z(static_cast<std::size_t>(no));
  for (int k = 1; k < no; ++k) occ_z[static_cast<std::size_t>(k)] = median(oz[static_cast<std::size_t>(k)]);
  // each part's median depth and the occluder parts it touches
  std::vector<float> part_z(static_cast<std::size_t>(n), 0.0f);
  std::vector<std::vector<int>> touches(static_cast<std::size_t>(n));
  std::vector<float> zs;
  for (int l = 1; l < n; ++l) {
    const cv::Rect box = part_box(stats, l);
    zs.clear();
    std::vector<int>& t = touches[static_cast<std::size_t>(l)];
    for (int r = box.y; r < box.y + box.height; ++r)
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (labels.at<int>(r, c) != l) continue;
        zs.push_back(z.at<float>(r, c));
        const int k = occ_labels.at<int>(r, c);
        if (k > 0 && std::find(t.begin(), t.end(), k) == t.end()) t.push_back(k);
      }
    part_z[static_cast<std::size_t>(l)] = median(zs);
  }
  // parts behind the same occluder, near each other in depth and within a hand's extent, joined
  PartUnion& u = js.parts;
  u.reset(stats, n);
  std::vector<int> behind;  // the parts that touch an occluder in front of them
  for (int l = 1; l < n; ++l)
    for (int k : touches[static_cast<std::size_t>(l)])
      if (occ_z[static_cast<std::size_t>(k)] < part_z[static_cast<std::size_t>(l)] - kInFront &&
          !hidden[static_cast<std::size_t>(l)]) {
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
      for (int k : ta)
        if (std::find(tb.begin(), tb.end(), k) != tb.end() &&
            occ_z[static_cast<std::size_t>(k)] < std::min(za, zb) - kInFront)
          shared = true;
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

int complete_hidden(cv::Mat& mask, cv::Mat& hidden, const cv::Mat& z, cv::Mat& zf) {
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
