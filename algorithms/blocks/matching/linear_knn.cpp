#include "algorithms/blocks/matching/linear_knn.hpp"

#include <cfloat>
#include <cmath>
#include <limits>

#include <opencv2/features2d.hpp>
#include <opencv2/flann.hpp>

namespace rgbd::blocks {
namespace {

constexpr int kLanes = 8;
constexpr int kGroup = 4;  // blocks measured together
// Element-wise IEEE float arithmetic on kLanes values (two SSE registers on the baseline x86-64 target, one AVX
// register where there is one): lane j computes exactly what the scalar code computes for its row.
typedef float Lanes __attribute__((vector_size(kLanes * sizeof(float))));

/// Train rows transposed in blocks of kLanes: packed[b * cols + d] holds column d of rows b*kLanes ... b*kLanes+7
/// (zero past the last row; those lanes are never read back).
std::vector<Lanes> pack_rows(const cv::Mat& train) {
  const int blocks = (train.rows + kLanes - 1) / kLanes;
  std::vector<Lanes> packed(size_t(blocks) * train.cols);
  for (int r = 0; r < train.rows; ++r) {
    const float* row = train.ptr<float>(r);
    Lanes* block = packed.data() + size_t(r / kLanes) * train.cols;
    for (int d = 0; d < train.cols; ++d) block[d][r % kLanes] = row[d];
  }
  return packed;
}

/// cvflann::L2<float>::operator()(train row, query, cols) for the rows of G consecutive blocks: (train - query)
/// squared, four at a time summed left to right and added to the total, then the last 0-3 one by one
/// (opencv2/flann/dist.h). G blocks at once give G independent running totals, so the additions overlap.
template <int G>
void squared_distances(const Lanes* blocks, const float* q, int cols, Lanes* result) {
  for (int g = 0; g < G; ++g) result[g] = Lanes{};
  int d = 0;
  for (; d + 3 < cols; d += 4)
    for (int g = 0; g < G; ++g) {
      const Lanes* b = blocks + size_t(g) * cols;
      const Lanes d0 = b[d] - q[d], d1 = b[d + 1] - q[d + 1], d2 = b[d + 2] - q[d + 2], d3 = b[d + 3] - q[d + 3];
      result[g] += d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
    }
  for (; d < cols; ++d)
    for (int g = 0; g < G; ++g) {
      const Lanes d0 = blocks[size_t(g) * cols + d] - q[d];
      result[g] += d0 * d0;
    }
}

/// FLANN's KNNUniqueResultSet for candidates offered in increasing index: the k least by (distance, index).
/// A candidate is refused unless below the worst kept (FLT_MAX until k are kept); a later index goes after
/// every kept one of the same distance.
class KBest {
 public:
  explicit KBest(int k) : k_(size_t(k)) { kept_.reserve(k_ + 1); }

  void offer(float dist, int index) {
    if (dist >= worst_) return;
    auto at = kept_.end();
    while (at != kept_.begin() && (at - 1)->distance > dist) --at;
    kept_.insert(at, cv::DMatch(0, index, 0, dist));
    if (kept_.size() > k_) kept_.pop_back();
    if (kept_.size() == k_) worst_ = kept_.back().distance;
  }

  /// The kept ones as the matcher reports them: query index set, distance sqrt(squared distance).
  std::vector<cv::DMatch> matches(int query) const {
    std::vector<cv::DMatch> out = kept_;
    for (auto& m : out) m.queryIdx = query, m.distance = std::sqrt(m.distance);
    return out;
  }

 private:
  size_t k_;
  float worst_ = std::numeric_limits<float>::max();
  std::vector<cv::DMatch> kept_;
};

bool all_finite(const cv::Mat& m) { return cv::checkRange(m, true, nullptr, -FLT_MAX, FLT_MAX); }

}  // namespace

std::vector<std::vector<cv::DMatch>> linear_knn_l2(const cv::Mat& query, const cv::Mat& train, int k) {
  std::vector<std::vector<cv::DMatch>> knn;
  if (query.type() != CV_32F || train.type() != CV_32F || query.cols != train.cols || k <= 0 || train.empty() ||
      !all_finite(query) || !all_finite(train)) {
    cv::FlannBasedMatcher(cv::makePtr<cv::flann::LinearIndexParams>()).knnMatch(query, train, knn, k);
    return knn;
  }
  const std::vector<Lanes> packed = pack_rows(train);
  const int cols = train.cols, blocks = (train.rows + kLanes - 1) / kLanes;
  knn.reserve(query.rows);
  for (int i = 0; i < query.rows; ++i) {
    const float* q = query.ptr<float>(i);
    KBest best(std::min(k, train.rows));
    auto offer = [&](const Lanes* dist, int first_block, int n) {
      for (int g = 0; g < n; ++g)
        for (int j = 0, r = (first_block + g) * kLanes; j < kLanes && r < train.rows; ++j, ++r)
          best.offer(dist[g][j], r);
    };
    Lanes dist[kGroup];
    int b = 0;
    for (; b + kGroup <= blocks; b += kGroup) {
      squared_distances<kGroup>(packed.data() + size_t(b) * cols, q, cols, dist);
      offer(dist, b, kGroup);
    }
    for (; b < blocks; ++b) {
      squared_distances<1>(packed.data() + size_t(b) * cols, q, cols, dist);
      offer(dist, b, 1);
    }
    knn.push_back(best.matches(i));
  }
  return knn;
}

}  // namespace rgbd::blocks
