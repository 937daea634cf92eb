// OctoMap keeps occupancy (log-odds, ray-cast free space); a hash map keyed by the voxel's OcTreeKey
// keeps the label votes and the points' mean height of each occupied voxel. A voxel that the rays
// show free loses its votes, so the terrain never keeps a surface that has gone.
#include "safe_locomotion/mapping/semantic_octomap.hpp"

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

namespace safe_locomotion::mapping {

std::string validate(const SemanticMapParameters& p) {
  if (!(p.resolution >= 0.005 && p.resolution <= 0.2)) return "resolution must be in [0.005, 0.2] m";
  if (!(p.max_range > 0.0 && std::isfinite(p.max_range))) return "max_range must be finite and > 0";
  if (!(p.label_memory >= 1.0 && std::isfinite(p.label_memory))) return "label_memory must be finite and >= 1";
  if (p.ray_decimation < 1 || p.ray_decimation > 8 || (p.ray_decimation & (p.ray_decimation - 1))) {
    return "ray_decimation must be 1, 2, 4 or 8";
  }
  if (!(p.hit_probability > 0.5 && p.hit_probability < 1.0)) return "hit_probability must be in (0.5, 1)";
  if (!(p.miss_probability > 0.0 && p.miss_probability < 0.5)) return "miss_probability must be in (0, 0.5)";
  return {};
}

SemanticOctoMap::SemanticOctoMap(const SemanticMapParameters& parameters, std::vector<std::string> class_names)
    : parameters_(parameters), class_names_(std::move(class_names)), tree_(parameters.resolution) {
  const std::string why = validate(parameters_);
  if (!why.empty()) throw std::invalid_argument("semantic map: " + why);
  if (class_names_.empty()) throw std::invalid_argument("semantic map: no class names");
  tree_.setProbHit(parameters_.hit_probability);
  tree_.setProbMiss(parameters_.miss_probability);
}

InsertReport SemanticOctoMap::insert(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3d& origin) {
  if (!origin.allFinite()) throw std::invalid_argument("semantic map: the sensor origin is not finite");
  const auto start = std::chrono::steady_clock::now();
  InsertReport report;
  // One ray per endpoint voxel (as OctoMap's discretized insertion): a dense cloud puts many
  // points in a voxel, and the rays are what costs.
  octomap::Pointcloud scan;  // endpoints of the rays that clear free space
  scan.reserve(cloud.size());
  octomap::KeySet endpoint_voxels, ray_blocks;
  const auto block_mask = static_cast<octomap::key_type>(~(parameters_.ray_decimation - 1));
  std::vector<const pcl::PointXYZL*> kept;
  kept.reserve(cloud.size());
  const octomap::point3d o(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                           static_cast<float>(origin.z()));
  const double max2 = parameters_.max_range * parameters_.max_range;
  for (const pcl::PointXYZL& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.label >= class_names_.size()) {
      ++report.dropped;
      continue;
    }
    const octomap::point3d q(p.x, p.y, p.z);
    ++report.points;
    if ((q - o).norm_sq() <= max2) kept.push_back(&p);  // beyond max_range only the ray counts
    const octomap::OcTreeKey key = tree_.coordToKey(q);
    if (!endpoint_voxels.insert(key).second) continue;
    const octomap::OcTreeKey block(key[0] & block_mask, key[1] & block_mask, key[2] & block_mask);
    if (ray_blocks.insert(block).second) scan.push_back(tree_.keyToCoord(key));
  }
  octomap::KeySet free_cells, ray_ends;
  tree_.computeUpdate(scan, o, free_cells, ray_ends, parameters_.max_range);
  for (const octomap::OcTreeKey& key : free_cells) {
    if (endpoint_voxels.count(key)) continue;  // a hit wins over a miss in the same scan
    const octomap::OcTreeNode* node = tree_.updateNode(key, false, true);
    if (node && !tree_.isNodeOccupied(node)) labels_.erase(key);
  }
  for (const octomap::OcTreeKey& key : endpoint_voxels) {
    const octomap::point3d c = tree_.keyToCoord(key);
    if ((c - o).norm_sq() <= max2) tree_.updateNode(key, true, true);
  }
  tree_.updateInnerOccupancy();
  const std::size_t classes = class_names_.size();
  for (const pcl::PointXYZL* p : kept) {
    const octomap::OcTreeKey key = tree_.coordToKey(p->x, p->y, p->z);
    VoxelLabels& v = labels_[key];
    if (v.votes.empty()) v.votes.assign(classes, 0.0f);
    v.votes[p->label] += 1.0f;
    v.z_sum += p->z;
    v.z_weight += 1.0;
    double total = 0.0;
    for (float x : v.votes) total += x;
    if (total > parameters_.label_memory) {  // forget slowly: new evidence can overturn old votes
      const double f = parameters_.label_memory / total;
      for (float& x : v.votes) x = static_cast<float>(x * f);
      v.z_sum *= f;
      v.z_weight *= f;
    }
  }
  report.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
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
        if (!std::isnan(height[i]) && height[i] >= top) continue;
        if (std::isnan(height[i])) ++filled;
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
