// OctoMap keeps occupancy (log-odds); a hash map keyed by the voxel's OcTreeKey keeps the label
// votes and the points' mean height of each occupied voxel. A voxel that a scan sees through gets
// a miss and, once free, loses its votes, so the terrain never keeps a surface that has gone.
// Seen-through is read off the scan's nearest return per direction (a z-buffer) instead of walking
// each ray through the octree: in segmentation_bench, OctoMap's computeUpdate rays and their misses
// were 60 % and 31 % of a discretized insertion of a Fig. 9 cloud (214 ms), this takes 11 ms.
#include "safe_locomotion/mapping/semantic_octomap.hpp"

#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

namespace safe_locomotion::mapping {

std::string validate(const SemanticMapParameters& p) {
  if (!(p.resolution >= 0.005 && p.resolution <= 0.2)) return "resolution must be in [0.005, 0.2] m";
  if (!(p.max_range > 0.0 && std::isfinite(p.max_range))) return "max_range must be finite and > 0";
  if (!(p.label_memory >= 1.0 && std::isfinite(p.label_memory))) return "label_memory must be finite and >= 1";
  if (!(p.clearing_angle >= 0.001 && p.clearing_angle <= 0.1)) return "clearing_angle must be in [0.001, 0.1]";
  if (!(p.clearing_margin >= p.resolution && std::isfinite(p.clearing_margin))) {
    return "clearing_margin must be finite and >= resolution";
  }
  if (!(p.hit_probability > 0.5 && p.hit_probability < 1.0)) return "hit_probability must be in (0.5, 1)";
  if (!(p.miss_probability > 0.0 && p.miss_probability < 0.5)) return "miss_probability must be in (0, 0.5)";
  return {};
}

namespace {
const SemanticMapParameters& checked(const SemanticMapParameters& p) {
  const std::string why = validate(p);
  if (!why.empty()) throw std::invalid_argument("semantic map: " + why);
  return p;
}
}  // namespace

SemanticOctoMap::SemanticOctoMap(const SemanticMapParameters& parameters, std::vector<std::string> class_names)
    : parameters_(checked(parameters)),
      class_names_(std::move(class_names)),
      tree_(parameters_.resolution),
      ranges_(parameters_.clearing_angle) {
  if (class_names_.empty()) throw std::invalid_argument("semantic map: no class names");
  tree_.setProbHit(parameters_.hit_probability);
  tree_.setProbMiss(parameters_.miss_probability);
}

InsertReport SemanticOctoMap::insert(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3d& origin) {
  if (!origin.allFinite()) throw std::invalid_argument("semantic map: the sensor origin is not finite");
  const auto start = std::chrono::steady_clock::now();
  InsertReport report;
  const Eigen::Vector3f o = origin.cast<float>();
  binScan(cloud, o, report);
  clearSeenThrough(o, report);  // before the hits: the scan's new voxels need no test
  addHits(report);
  report.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

void SemanticOctoMap::binScan(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3f& o,
                              InsertReport& report) {
  const std::size_t classes = class_names_.size();
  const float max_range = static_cast<float>(parameters_.max_range);
  ranges_.clear();
  scan_index_.clear();
  scan_voxels_.clear();
  scan_votes_.clear();
  for (const pcl::PointXYZL& p : cloud) {
    octomap::OcTreeKey key;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.label >= classes ||
        !tree_.coordToKeyChecked(p.x, p.y, p.z, key)) {
      ++report.dropped;
      continue;
    }
    ++report.points;
    const Eigen::Vector3f d = Eigen::Vector3f(p.x, p.y, p.z) - o;
    const float range = d.norm();
    ranges_.add(d, std::min(range, max_range));
    if (range > max_range) continue;  // the ray counts, up to max_range; no endpoint
    const auto [it, added] = scan_index_.try_emplace(key, static_cast<std::uint32_t>(scan_voxels_.size()));
    if (added) {
      scan_voxels_.push_back({key, 0.0, 0});
      scan_votes_.resize(scan_votes_.size() + classes, 0.0f);
    }
    ScanVoxel& v = scan_voxels_[it->second];
    v.z_sum += p.z;
    ++v.count;
    scan_votes_[it->second * classes + p.label] += 1.0f;
  }
}

void SemanticOctoMap::clearSeenThrough(const Eigen::Vector3f& o, InsertReport& report) {
  const float max_range = static_cast<float>(parameters_.max_range);
  const float margin = static_cast<float>(parameters_.clearing_margin);
  const float resolution = static_cast<float>(tree_.getResolution());
  const float bin = static_cast<float>(parameters_.clearing_angle);
  for (auto it = labels_.begin(); it != labels_.end();) {
    const octomap::point3d c = tree_.keyToCoord(it->first);
    const Eigen::Vector3f d = Eigen::Vector3f(c.x(), c.y(), c.z()) - o;
    const float range = d.norm();
    // Along a ray of inclination a, the centre of a level surface's voxel lies up to
    // resolution / 2 / sin(a) before the surface, and the surface within one direction bin spans
    // range * clearing_angle / sin(a): a grazing ray passes through the voxels of the floor it
    // ends on, and a bin's nearest return may lie at the far end of its strip of floor; neither
    // may clear the floor.
    const float span =
        (0.5f * resolution + range * bin) / std::max(0.05f, std::abs(d.z()) / std::max(range, resolution));
    const float nearest = ranges_.nearest(d);  // +inf: no return in that direction, nothing seen
    if (range < resolution || range > max_range || !std::isfinite(nearest) || !(range < nearest - margin - span) ||
        scan_index_.count(it->first)) {  // a hit wins over a miss in the same scan
      ++it;
      continue;
    }
    ++report.cleared_voxels;
    const octomap::OcTreeNode* node = tree_.updateNode(it->first, false, /*lazy_eval=*/true);
    it = (node && tree_.isNodeOccupied(node)) ? std::next(it) : labels_.erase(it);
  }
}

void SemanticOctoMap::addHits(InsertReport& report) {
  const std::size_t classes = class_names_.size();
  const double memory = parameters_.label_memory;
  for (std::size_t s = 0; s < scan_voxels_.size(); ++s) {
    const ScanVoxel& hit = scan_voxels_[s];
    tree_.updateNode(hit.key, true, /*lazy_eval=*/true);
    VoxelLabels& v = labels_[hit.key];
    if (v.votes.empty()) v.votes.assign(classes, 0.0f);
    double total = 0.0;
    for (std::size_t k = 0; k < classes; ++k) total += v.votes[k] += scan_votes_[s * classes + k];
    v.z_sum += hit.z_sum;
    v.z_weight += hit.count;
    if (total > memory) {  // forget slowly: new evidence can overturn old votes
      const double f = memory / total;
      for (float& x : v.votes) x = static_cast<float>(x * f);
      v.z_sum *= f;
      v.z_weight *= f;
    }
  }
  report.hit_voxels = scan_voxels_.size();
  // Inner nodes hold the maximum of their children (OctoMap's convention) for readers of tree().
  tree_.updateInnerOccupancy();
}

std::size_t SemanticOctoMap::addStanceSole(const Eigen::Isometry3d& sole, double length, double width) {
  if (!sole.matrix().allFinite()) throw std::invalid_argument("semantic map: the sole pose is not finite");
  if (!(length > 0.0 && length <= 1.0 && width > 0.0 && width <= 1.0)) {
    throw std::invalid_argument("semantic map: the sole footprint must be in (0, 1] m each way");
  }
  const double resolution = tree_.getResolution();
  const double step = 0.5 * resolution;  // every voxel under the footprint gets a sample
  constexpr double kRing = 0.1;          // what surrounds the sole [m]
  octomap::KeySet under, around;
  for (double x = -0.5 * length - kRing; x <= 0.5 * length + kRing + 1e-9; x += step) {
    for (double y = -0.5 * width - kRing; y <= 0.5 * width + kRing + 1e-9; y += step) {
      const bool inside = std::abs(x) <= 0.5 * length + 1e-9 && std::abs(y) <= 0.5 * width + 1e-9;
      // Just below the sole plane; around it also the layer above, where the floor's points fall.
      for (const double z : {-0.25 * resolution, 0.75 * resolution}) {
        if (inside && z > 0.0) continue;
        const Eigen::Vector3d p = sole * Eigen::Vector3d(x, y, z);
        octomap::OcTreeKey key;
        if (tree_.coordToKeyChecked(p.x(), p.y(), p.z(), key)) (inside ? under : around).insert(key);
      }
    }
  }
  // The material around the sole, as one vote: the robot stands on what it stood on the way there.
  std::vector<float> ring(class_names_.size(), 0.0f);
  float ring_total = 0.0f;
  for (const octomap::OcTreeKey& key : around) {
    const auto it = labels_.find(key);
    if (it == labels_.end() || under.count(key)) continue;
    for (std::size_t k = 0; k < ring.size(); ++k) ring[k] += it->second.votes[k], ring_total += it->second.votes[k];
  }
  for (const octomap::OcTreeKey& key : under) {
    tree_.updateNode(key, true, /*lazy_eval=*/true);
    if (ring_total <= 0.0f) continue;
    VoxelLabels& v = labels_[key];
    float total = 0.0f;
    for (float x : v.votes) total += x;
    if (total > 0.0f) continue;  // seen before: its own votes stay
    v.votes.resize(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) v.votes[k] = ring[k] / ring_total;
    v.z_sum = sole.translation().z();  // the surface is where the sole stands
    v.z_weight = 1.0;
  }
  tree_.updateInnerOccupancy();
  return under.size();
}

const VoxelLabels* SemanticOctoMap::labelsAt(const Eigen::Vector3d& point) const {
  const octomap::OcTreeKey key = tree_.coordToKey(point.x(), point.y(), point.z());
  const octomap::OcTreeNode* node = tree_.search(key);
  if (!node || !tree_.isNodeOccupied(node)) return nullptr;
  const auto it = labels_.find(key);
  return it == labels_.end() ? nullptr : &it->second;
}

std::size_t SemanticOctoMap::labelledVoxels() const { return labels_.size(); }

std::size_t SemanticOctoMap::extractTerrain(terrain::TerrainMap& map, double min_z, double max_z,
                                            const std::vector<std::string>& not_terrain) const {
  map.clear();
  const terrain::GridGeometry& g = map.geometry();
  if (map.cellCount() == 0) return 0;
  const std::set<std::string> skip(not_terrain.begin(), not_terrain.end());
  std::vector<terrain::LabelId> map_label(class_names_.size());
  std::vector<bool> is_terrain(class_names_.size());
  for (std::size_t c = 0; c < class_names_.size(); ++c) {
    is_terrain[c] = !skip.count(class_names_[c]);
    map_label[c] = is_terrain[c] ? map.labelId(class_names_[c]) : terrain::kNoLabel;
  }
  const octomap::point3d lo(static_cast<float>(g.origin.x()), static_cast<float>(g.origin.y()), static_cast<float>(min_z));
  const octomap::point3d hi(static_cast<float>(g.origin.x() + g.size_x * g.resolution),
                            static_cast<float>(g.origin.y() + g.size_y * g.resolution), static_cast<float>(max_z));
  std::vector<float>& height = map.height();
  std::vector<terrain::LabelId>& label = map.label();
  std::vector<float>& confidence = map.confidence();
  std::vector<std::uint16_t>& observations = map.observations();
  std::size_t filled = 0;
  std::vector<float> top_voxel(map.cellCount(), -std::numeric_limits<float>::infinity());  // centre z [m]
  for (auto it = tree_.begin_leafs_bbx(lo, hi), end = tree_.end_leafs_bbx(); it != end; ++it) {
    if (!tree_.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const octomap::point3d c = it.getCoordinate();
    float top = static_cast<float>(c.z() + 0.5 * size);
    terrain::LabelId id = terrain::kNoLabel;
    float share = 0.0f;
    float votes = 0.0f;
    const auto found = labels_.find(it.getKey());
    if (found != labels_.end() && size <= tree_.getResolution() * 1.01) {
      const VoxelLabels& v = found->second;
      std::size_t best = 0;
      float total = 0.0f;
      for (std::size_t k = 0; k < v.votes.size(); ++k) {
        total += v.votes[k];
        if (v.votes[k] > v.votes[best]) best = k;
      }
      if (!is_terrain[best]) continue;  // the robot or no surface: look at the voxel below
      id = map_label[best];
      share = total > 0.0f ? v.votes[best] / total : 0.0f;
      votes = total;
      if (v.z_weight > 0.0) top = static_cast<float>(v.z_sum / v.z_weight);
    }
    // A pruned leaf covers several cells.
    const double half = 0.5 * size;
    for (double x = c.x() - half + 0.5 * g.resolution; x < c.x() + half; x += g.resolution) {
      for (double y = c.y() - half + 0.5 * g.resolution; y < c.y() + half; y += g.resolution) {
        int ix, iy;
        if (!map.cellAt(x, y, &ix, &iy)) continue;
        const std::size_t i = map.index(ix, iy);
        if (top_voxel[i] >= c.z()) continue;  // the column's top voxel wins, whatever its points' mean
        if (std::isnan(height[i])) ++filled;
        top_voxel[i] = c.z();
        height[i] = top;
        label[i] = id;
        confidence[i] = share;
        observations[i] = static_cast<std::uint16_t>(std::min(65535.0f, votes));
      }
    }
  }
  map.touch();
  return filled;
}

}  // namespace safe_locomotion::mapping
