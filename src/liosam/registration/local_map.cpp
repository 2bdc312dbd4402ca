#include "liosam/registration/local_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace liosam::registration {

LocalMapParams localMapParamsFrom(const Config& config) {
  LocalMapParams params;
  params.edge_leaf = config.features.mapping_corner_leaf;
  params.plane_leaf = config.features.mapping_surf_leaf;
  return params;
}

LocalMap::LocalMap(const LocalMapParams& params)
    : params_(params),
      edges_(params.edge_leaf, params.search_radius),
      planes_(params.plane_leaf, params.search_radius) {}

void LocalMap::addKeyframe(int id, const PointCloud& edges_world,
                           const PointCloud& planes_world) {
  if (contains(id)) throw std::invalid_argument("LocalMap::addKeyframe: id already in the map");
  edges_.add(id, edges_world);
  planes_.add(id, planes_world);
  order_.push_back(id);
}

bool LocalMap::removeKeyframe(int id) {
  if (!edges_.remove(id)) return false;
  planes_.remove(id);
  order_.erase(std::find(order_.begin(), order_.end(), id));
  return true;
}

void LocalMap::clear() {
  edges_.clear();
  planes_.clear();
  order_.clear();
}

}  // namespace liosam::registration
