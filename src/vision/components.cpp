// The connected parts of a mask with their statistics (detector_model.h, parts_of), as
// cv::connectedComponentsWithStats gives them, in a fraction of its time. OpenCV 4.6 updates
// its statistics pixel by pixel (0.5 ms for a 250x250 hand box on this machine, ten times its
// labelling alone) and labels a box of any size in parallel stripes, whose hand-off to the
// second thread cost more than it saved: the two were a fifth of the detector's time.
//
// Here the mask's rows are read as runs of set pixels; the runs that touch (8-connected: they
// overlap, or meet at a corner, in consecutive rows) are joined in a union-find; the labels are
// numbered as OpenCV numbers them, and the statistics are summed a run at a time. OpenCV's
// block-based labelling scans 2x2 blocks, a block row at a time, and gives each part the next
// label at the first block in that order that holds a pixel of it (two parts never share a
// block: any two pixels of a 2x2 block are 8-connected), so a part's label is its rank by
// (its first block row, its first block column in that row).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/detector_model.h"

namespace vision::detail {
namespace {

struct Run {
  int row, c0, c1;  // columns c0..c1, inclusive
};

struct Part {
  int br = std::numeric_limits<int>::max(), bc = 0;  // its first 2x2 block's row and column
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1;
  std::uint64_t area = 0, sx = 0, sy = 0;  // pixels; sums of their columns and rows
  int label = 0;
};

struct Scratch {
  std::vector<Run> runs;
  std::vector<int> row_start;  // runs of row r: [row_start[r], row_start[r + 1])
  std::vector<int> parent;     // by run
  std::vector<int> part_of;    // by run: its part
  std::vector<Part> parts;
  std::vector<int> order;
};

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    int& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)];  // halving
    i = p;
  }
  return i;
}

void join(std::vector<int>& parent, int a, int b) {
  a = root(parent, a);
  b = root(parent, b);
  if (a == b) return;
  if (a < b) std::swap(a, b);
  parent[static_cast<std::size_t>(a)] = b;
}

// the labels, and the statistics unless stats is null
int label_parts(const cv::Mat& mask, cv::Mat& labels, cv::Mat* stats, cv::Mat* centroids) {
  CV_Assert(mask.type() == CV_8UC1);
  thread_local Scratch s;
  const int rows = mask.rows, cols = mask.cols;
  s.runs.clear();
  s.row_start.assign(static_cast<std::size_t>(rows) + 1, 0);
  for (int r = 0; r < rows; ++r) {
    s.row_start[static_cast<std::size_t>(r)] = static_cast<int>(s.runs.size());
    const uchar* m = mask.ptr<uchar>(r);
    for (int c = 0; c < cols;) {
      // the unset pixels skipped eight at a time, the run's end found by memchr
      std::uint64_t word;
      while (c + 8 <= cols && (std::memcpy(&word, m + c, 8), word == 0)) c += 8;
      while (c < cols && !m[c]) ++c;
      if (c == cols) break;
      const void* end = std::memchr(m + c, 0, static_cast<std::size_t>(cols - c));
      const int e = end ? static_cast<int>(static_cast<const uchar*>(end) - m) : cols;
      s.runs.push_back({r, c, e - 1});
      c = e;
    }
  }
  s.row_start[static_cast<std::size_t>(rows)] = static_cast<int>(s.runs.size());
  const int nr = static_cast<int>(s.runs.size());
  s.parent.resize(static_cast<std::size_t>(nr));
  for (int i = 0; i < nr; ++i) s.parent[static_cast<std::size_t>(i)] = i;
  // each run joined to the runs of the row above it touches
  for (int r = 1; r < rows; ++r) {
    int j = s.row_start[static_cast<std::size_t>(r - 1)];
    const int j_end = s.row_start[static_cast<std::size_t>(r)];
    const int i_end = s.row_start[static_cast<std::size_t>(r + 1)];
    for (int i = j_end; i < i_end; ++i) {
      const Run& cur = s.runs[static_cast<std::size_t>(i)];
      while (j < j_end && s.runs[static_cast<std::size_t>(j)].c1 < cur.c0 - 1) ++j;
      for (int k = j; k < j_end && s.runs[static_cast<std::size_t>(k)].c0 <= cur.c1 + 1; ++k)
        join(s.parent, i, k);
    }
  }
  // the parts, their first blocks and statistics
  s.parts.clear();
  s.part_of.resize(static_cast<std::size_t>(nr));
  for (int i = 0; i < nr; ++i) {
    const int rt = root(s.parent, i);
    if (rt == i) {
      s.part_of[static_cast<std::size_t>(i)] = static_cast<int>(s.parts.size());
      s.parts.emplace_back();
    } else {
      s.part_of[static_cast<std::size_t>(i)] = s.part_of[static_cast<std::size_t>(rt)];
    }
    const Run& run = s.runs[static_cast<std::size_t>(i)];
    Part& p = s.parts[static_cast<std::size_t>(s.part_of[static_cast<std::size_t>(i)])];
    // the runs come in rows' order: the first one of a part lies in its first block row
    if (p.br == std::numeric_limits<int>::max()) {
      p.br = run.row / 2;
      p.bc = run.c0 / 2;
    } else if (run.row / 2 == p.br) {
      p.bc = std::min(p.bc, run.c0 / 2);
    }
    const std::uint64_t len = static_cast<std::uint64_t>(run.c1 - run.c0 + 1);
    p.x0 = std::min(p.x0, run.c0);
    p.x1 = std::max(p.x1, run.c1);
    p.y0 = std::min(p.y0, run.row);
    p.y1 = std::max(p.y1, run.row);
    p.area += len;
    p.sx += (static_cast<std::uint64_t>(run.c0) + static_cast<std::uint64_t>(run.c1)) * len / 2;
    p.sy += static_cast<std::uint64_t>(run.row) * len;
  }
  const int np = static_cast<int>(s.parts.size());
  s.order.resize(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k) s.order[static_cast<std::size_t>(k)] = k;
  std::sort(s.order.begin(), s.order.end(), [&](int a, int b) {
    const Part& pa = s.parts[static_cast<std::size_t>(a)];
    const Part& pb = s.parts[static_cast<std::size_t>(b)];
    return pa.br != pb.br ? pa.br < pb.br : pa.bc < pb.bc;
  });
  for (int k = 0; k < np; ++k) s.parts[static_cast<std::size_t>(s.order[static_cast<std::size_t>(k)])].label = k + 1;

  labels.create(rows, cols, CV_32SC1);
  for (int r = 0; r < rows; ++r) {
    int* l = labels.ptr<int>(r);
    int c = 0;
    for (int i = s.row_start[static_cast<std::size_t>(r)]; i < s.row_start[static_cast<std::size_t>(r) + 1]; ++i) {
      const Run& run = s.runs[static_cast<std::size_t>(i)];
      std::fill(l + c, l + run.c0, 0);
      std::fill(l + run.c0, l + run.c1 + 1,
                s.parts[static_cast<std::size_t>(s.part_of[static_cast<std::size_t>(i)])].label);
      c = run.c1 + 1;
    }
    std::fill(l + c, l + cols, 0);
  }

  const int n = np + 1;
  if (!stats) return n;
  stats->create(n, cv::CC_STAT_MAX, CV_32SC1);
  centroids->create(n, 2, CV_64FC1);
  // the background: every pixel no run holds
  {
    Part bg;
    std::uint64_t set = 0, set_sx = 0, set_sy = 0;
    for (const Part& p : s.parts) set += p.area, set_sx += p.sx, set_sy += p.sy;
    const std::uint64_t all = static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols);
    bg.area = all - set;
    // the sums over the whole image, less the parts'
    const std::uint64_t R = static_cast<std::uint64_t>(rows), C = static_cast<std::uint64_t>(cols);
    bg.sx = (C * (C - 1) / 2) * R - set_sx;
    bg.sy = (R * (R - 1) / 2) * C - set_sy;
    // its box: the rows and columns with at least one pixel not set
    for (int r = 0; r < rows; ++r) {
      const int a = s.row_start[static_cast<std::size_t>(r)], b = s.row_start[static_cast<std::size_t>(r) + 1];
      int covered = 0;
      for (int i = a; i < b; ++i) covered += s.runs[static_cast<std::size_t>(i)].c1 - s.runs[static_cast<std::size_t>(i)].c0 + 1;
      if (covered == cols) continue;
      bg.y0 = std::min(bg.y0, r);
      bg.y1 = std::max(bg.y1, r);
      // the row's first and last columns not set
      const int first = (a == b || s.runs[static_cast<std::size_t>(a)].c0 > 0) ? 0 : s.runs[static_cast<std::size_t>(a)].c1 + 1;
      const int last = (a == b || s.runs[static_cast<std::size_t>(b - 1)].c1 < cols - 1)
                           ? cols - 1
                           : s.runs[static_cast<std::size_t>(b - 1)].c0 - 1;
      bg.x0 = std::min(bg.x0, first);
      bg.x1 = std::max(bg.x1, last);
    }
    auto write = [&](int k, const Part& p) {
      int* st = stats->ptr<int>(k);
      double* m = centroids->ptr<double>(k);
      if (p.area == 0) {  // as OpenCV 4.6 leaves a label no pixel has (the background of a full mask)
        st[cv::CC_STAT_LEFT] = -1;
        st[cv::CC_STAT_TOP] = std::numeric_limits<int>::max();
        st[cv::CC_STAT_WIDTH] = st[cv::CC_STAT_HEIGHT] = st[cv::CC_STAT_AREA] = 0;
        m[0] = m[1] = std::numeric_limits<double>::quiet_NaN();
        return;
      }
      st[cv::CC_STAT_LEFT] = p.x0;
      st[cv::CC_STAT_TOP] = p.y0;
      st[cv::CC_STAT_WIDTH] = p.x1 - p.x0 + 1;
      st[cv::CC_STAT_HEIGHT] = p.y1 - p.y0 + 1;
      st[cv::CC_STAT_AREA] = static_cast<int>(p.area);
      const double area = static_cast<double>(p.area);
      m[0] = static_cast<double>(p.sx) / area;
      m[1] = static_cast<double>(p.sy) / area;
    };
    write(0, bg);
    for (const Part& p : s.parts) write(p.label, p);
  }
  return n;
}

}  // namespace

int parts_of(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids) {
  return label_parts(mask, labels, &stats, &centroids);
}

int parts_of(const cv::Mat& mask, cv::Mat& labels) {
  return label_parts(mask, labels, nullptr, nullptr);
}

}  // namespace vision::detail
