// Joining the candidates' half-resolution skin parts (docs/vision.md, "The detector", step 2):
// the union of parts that are one hand, and a hand split into pieces by its own depth jumps.
#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/detector_model.h"

namespace vision::detail {

// (declared, with what they do, in detector_model.h)
void PartUnion::reset(const cv::Mat& stats, int n) {
  root.resize(static_cast<std::size_t>(std::max(n, 0)));
  std::iota(root.begin(), root.end(), 0);
  box.resize(root.size());
  for (int l = 1; l < n; ++l) box[static_cast<std::size_t>(l)] = part_box(stats, l);
  joined = 0;
}

int PartUnion::find(int l) const {
  while (root[static_cast<std::size_t>(l)] != l) l = root[static_cast<std::size_t>(l)];
  return l;
}

void PartUnion::join(int ra, int rb) {
  const int lo = std::min(ra, rb), hi = std::max(ra, rb);
  root[static_cast<std::size_t>(hi)] = lo;
  box[static_cast<std::size_t>(lo)] = united(ra, rb);
  ++joined;
}

void PartUnion::apply(cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids,
                      std::vector<uchar>& flag) const {
  if (joined == 0) return;
  const int n = static_cast<int>(root.size());
  for (int l = 1; l < n; ++l) {
    const int r0 = find(l);
    if (r0 == l) continue;
    const cv::Rect b = part_box(stats, l);
    for (int r = b.y; r < b.y + b.height; ++r)
      for (int c = b.x; c < b.x + b.width; ++c)
        if (labels.at<int>(r, c) == l) labels.at<int>(r, c) = r0;
    const double wa = stats.at<int>(r0, cv::CC_STAT_AREA), wb = stats.at<int>(l, cv::CC_STAT_AREA);
    for (int i = 0; i < 2; ++i)
      centroids.at<double>(r0, i) =
          (wa * centroids.at<double>(r0, i) + wb * centroids.at<double>(l, i)) / (wa + wb);
    stats.at<int>(r0, cv::CC_STAT_AREA) += stats.at<int>(l, cv::CC_STAT_AREA);
    flag[static_cast<std::size_t>(r0)] = 1;
    stats.at<int>(l, cv::CC_STAT_AREA) = 0;
  }
  for (int l = 1; l < n; ++l) {
    if (find(l) != l) continue;
    const cv::Rect& u = box[static_cast<std::size_t>(l)];
    stats.at<int>(l, cv::CC_STAT_LEFT) = u.x;
    stats.at<int>(l, cv::CC_STAT_TOP) = u.y;
    stats.at<int>(l, cv::CC_STAT_WIDTH) = u.width;
    stats.at<int>(l, cv::CC_STAT_HEIGHT) = u.height;
  }
}

int join_split_pieces(const cv::Mat& z, int step, double fx, double fy, cv::Mat& labels,
                      cv::Mat& stats, cv::Mat& centroids, int n, std::vector<uchar>& split,
                      SplitScratch& ss) {
  split.assign(static_cast<std::size_t>(std::max(n, 0)), 0);
  if (n < 3) return 0;
  // the pieces: parts of kLeastPiece pixels or more, smaller than a hand; their median depths
  std::vector<float>& piece_z = ss.piece_z;
  piece_z.assign(static_cast<std::size_t>(n), 0.0f);
  std::vector<float>& zs = ss.zs;
  int pieces = 0;
  for (int l = 1; l < n; ++l) {
    const int px = stats.at<int>(l, cv::CC_STAT_AREA);
    if (px < kLeastPiece) continue;
    const cv::Rect b = part_box(stats, l);
    zs.clear();
    for (int r = b.y; r < b.y + b.height; ++r)
      for (int c = b.x; c < b.x + b.width; ++c)
        if (labels.at<int>(r, c) == l) zs.push_back(z.at<float>(r, c));
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    const double zm = zs[zs.size() / 2];
    const double m2 = px * step * step * (zm / fx) * (zm / fy);
    if (m2 >= kLeastHand) continue;
    piece_z[static_cast<std::size_t>(l)] = static_cast<float>(zm);
    ++pieces;
  }
  if (pieces < 2) return 0;
  // pieces within kPieceGap pixels of each other, near in depth and together within a hand's
  // extent are one part
  PartUnion& u = ss.parts;
  u.reset(stats, n);
  for (int l = 1; l < n; ++l) {
    const float za = piece_z[static_cast<std::size_t>(l)];
    if (za <= 0.0f) continue;
    const cv::Rect b = part_box(stats, l);
    for (int r = b.y; r < b.y + b.height; ++r)
      for (int c = b.x; c < b.x + b.width; ++c) {
        if (labels.at<int>(r, c) != l) continue;
        for (int dr = -kPieceGap; dr <= kPieceGap; ++dr)
          for (int dc = -kPieceGap; dc <= kPieceGap; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr < 0 || cc < 0 || rr >= labels.rows || cc >= labels.cols) continue;
            const int m = labels.at<int>(rr, cc);
            if (m <= l) continue;  // each pair once, from its smaller label
            const float zb = piece_z[static_cast<std::size_t>(m)];
            if (zb <= 0.0f || std::abs(za - zb) > kPieceSpread) continue;
            if (std::abs(z.at<float>(r, c) - z.at<float>(rr, cc)) > kPieceDepth) continue;
            const int ra = u.find(l), rb = u.find(m);
            if (ra == rb) continue;
            const cv::Rect ub = u.united(ra, rb);
            const double extent =
                static_cast<double>(std::max(ub.width, ub.height) * step) * std::max(za, zb) / fx;
            if (extent <= kHandExtent) u.join(ra, rb);
          }
      }
  }
  u.apply(labels, stats, centroids, split);
  return u.joined;
}

}  // namespace vision::detail
