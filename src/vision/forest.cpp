// The forest flattened for voting (detector_model.h, FlatForest): the nodes of cv::ml::RTrees'
// trees, as its public accessors give them, in one array of 16-byte nodes.
#include <limits>

#include "vision/detector_model.h"

namespace vision::detail {

FlatForest FlatForest::of(const cv::ml::RTrees& trees) {
  FlatForest f;
  // no categorical split (its subset of categories): every split is a threshold
  if (!trees.isTrained() || trees.getVarCount() != kFeatures || !trees.getSubsets().empty())
    return f;
  const std::vector<cv::ml::DTrees::Node>& nodes = trees.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = trees.getSplits();
  f.nodes.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const cv::ml::DTrees::Node& n = nodes[i];
    Node& m = f.nodes[i];
    if (n.split < 0) {  // a leaf
      m.left = n.classIdx;
      continue;
    }
    const cv::ml::DTrees::Split& sp = splits[static_cast<std::size_t>(n.split)];
    // a feature beyond the sample's: not what this walk does
    if (sp.varIdx < 0 || sp.varIdx >= kFeatures || n.left < 0 || n.right < 0) return {};
    m.var = sp.varIdx;
    m.c = sp.c;
    m.left = n.left;
    m.right = n.right;
  }
  f.roots = trees.getRoots();
  // the class labels, in the order of the class indices: getVotes' first row
  cv::Mat sample(1, kFeatures, CV_32F, cv::Scalar(0)), votes;
  trees.getVotes(sample, votes, 0);
  for (int j = 0; j < votes.cols; ++j) f.labels.push_back(votes.at<int>(0, j));
  return f;
}

bool FlatForest::vote(const float* x, std::vector<int>& votes) const {
  // OpenCV's missing value: its trees then take a node's default direction or a substitute,
  // which this walk does not know
  constexpr float kMissing = std::numeric_limits<float>::max();
  for (int k = 0; k < kFeatures; ++k)
    if (x[k] == kMissing) return false;
  votes.assign(labels.size(), 0);
  for (const int root : roots) {
    int n = root;
    while (nodes[static_cast<std::size_t>(n)].var >= 0) {
      const Node& d = nodes[static_cast<std::size_t>(n)];
      n = x[d.var] <= d.c ? d.left : d.right;
    }
    ++votes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(n)].left)];
  }
  return true;
}

}  // namespace vision::detail
