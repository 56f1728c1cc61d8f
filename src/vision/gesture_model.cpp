// The gesture detector's classifier (docs/vision.md): a random forest over the features of
// gesture_detector.cpp, trained deterministically, and its model file (OpenCV FileStorage,
// refused when it was made for other features).
#include <filesystem>
#include <string>
#include <vector>

#include "vision/detector_model.h"
#include "vision/gesture_detector.h"

namespace vision {

using namespace detail;

int GestureDetector::feature_size() { return kFeatures; }

bool GestureDetector::trained() const {
  return model_ && model_->trees && model_->trees->isTrained();
}

void GestureDetector::train(const std::vector<std::vector<float>>& features,
                            const std::vector<int>& labels) {
  if (features.size() != labels.size() || features.empty())
    throw std::invalid_argument("vision: training needs as many labels as feature vectors (> 0)");
  cv::Mat X(static_cast<int>(features.size()), kFeatures, CV_32F);
  cv::Mat y(static_cast<int>(labels.size()), 1, CV_32S);
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (static_cast<int>(features[i].size()) != kFeatures)
      throw std::invalid_argument("vision: a feature vector of the wrong length");
    if (labels[i] < 0 || labels[i] > kNotAHand)
      throw std::invalid_argument("vision: a label outside 0..6");
    std::copy(features[i].begin(), features[i].end(), X.ptr<float>(static_cast<int>(i)));
    y.at<int>(static_cast<int>(i)) = labels[i];
  }
  auto trees = cv::ml::RTrees::create();
  trees->setMaxDepth(kMaxDepth);
  trees->setMinSampleCount(2);
  trees->setRegressionAccuracy(0);
  trees->setUseSurrogates(false);
  trees->setMaxCategories(kGestures + 1);
  trees->setCVFolds(0);
  trees->setCalculateVarImportance(false);
  trees->setActiveVarCount(kActiveVars);
  trees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, kTrees, 0));
  // RTrees draws its bootstrap samples and variable subsets from OpenCV's thread-local RNG:
  // seeded here, the same samples give the same forest
  cv::setRNGSeed(20240606);
  trees->train(cv::ml::TrainData::create(X, cv::ml::ROW_SAMPLE, y));
  model_ = std::make_unique<Model>();
  model_->trees = trees;
  model_->flat = FlatForest::of(*trees);
}

bool GestureDetector::classify(const HandObservation& obs,
                               std::array<double, kGestures>& scores) const {
  scores.fill(0.0);
  // the class labels and the votes for each: the flat forest's, or OpenCV's (row 0: the
  // labels; row 1: the votes)
  thread_local std::vector<int> opencv_labels, votes;
  const FlatForest& flat = model_->flat;
  const std::vector<int>* labels = &flat.labels;
  if (flat.empty() || !flat.vote(obs.features.data(), votes)) {
    cv::Mat sample(1, kFeatures, CV_32F, const_cast<float*>(obs.features.data()));
    cv::Mat v;
    model_->trees->getVotes(sample, v, 0);
    opencv_labels.assign(v.ptr<int>(0), v.ptr<int>(0) + v.cols);
    votes.assign(v.ptr<int>(1), v.ptr<int>(1) + v.cols);
    labels = &opencv_labels;
  }
  double hand = 0, other = 0;
  for (std::size_t j = 0; j < votes.size(); ++j) ((*labels)[j] == kNotAHand ? other : hand) += votes[j];
  // most trees say "not a hand": a sleeve, a leg, the body
  if (hand <= other || hand <= 0) return false;
  for (std::size_t j = 0; j < votes.size(); ++j) {
    const int cls = (*labels)[j];
    if (cls >= 0 && cls < kGestures) scores[cls] = votes[j] / hand;
  }
  return true;
}

void GestureDetector::save(const std::string& file) const {
  if (!trained()) throw ModelError(file + ": no trained model to save");
  try {
    cv::FileStorage fs(file, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw ModelError(file + ": cannot be written");
    fs << "tag" << kModelTag;
    fs << "feature_version" << kFeatureVersion;
    fs << "feature_size" << kFeatures;
    fs << "classes"
       << "[";
    for (const char* n : kNames) fs << n;
    fs << "not_a_hand";
    fs << "]";
    fs << "classifier"
       << "{";
    model_->trees->write(fs);
    fs << "}";
    fs.release();
  } catch (const cv::Exception& e) {
    throw ModelError(file + ": cannot be written: " + e.what());
  }
}

GestureDetector GestureDetector::load(const std::string& file, DetectorOptions options) {
  if (std::filesystem::is_directory(file))
    throw ModelError(file + ": is a folder, expected a model file");
  if (!std::filesystem::is_regular_file(file)) throw ModelError(file + ": no such model file");
  GestureDetector d(options);
  try {
    cv::FileStorage fs(file, cv::FileStorage::READ);
    if (!fs.isOpened()) throw ModelError(file + ": not a readable model (OpenCV FileStorage)");
    std::string tag;
    fs["tag"] >> tag;
    if (tag != kModelTag) throw ModelError(file + ": not a pilsim gesture detector model");
    int version = 0, size = 0;
    fs["feature_version"] >> version;
    fs["feature_size"] >> size;
    if (version != kFeatureVersion || size != kFeatures)
      throw ModelError(file + ": a model of feature version " + std::to_string(version) + " (" +
                       std::to_string(size) + " features); this detector needs version " +
                       std::to_string(kFeatureVersion) + " (" + std::to_string(kFeatures) + ")");
    auto trees = cv::ml::RTrees::create();
    trees->read(fs["classifier"]);
    if (!trees->isTrained() || trees->getVarCount() != kFeatures)
      throw ModelError(file + ": the classifier is missing or broken");
    d.model_ = std::make_unique<Model>();
    d.model_->trees = trees;
    d.model_->flat = FlatForest::of(*trees);
  } catch (const cv::Exception& e) {
    throw ModelError(file + ": not a readable model: " + e.what());
  }
  return d;
}

}  // namespace vision
