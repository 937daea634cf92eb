// Analytic ray casting: every pixel's ray is intersected with the floor plane, then each primitive
// is tested only inside its projected screen rectangle (its bounding box corners), so the cost is
// the image plus the pixels the objects cover. Depth is z in the optical frame because the
// per-pixel direction has unit z.
#include "safe_locomotion/sim/camera.hpp"

#include "depth_dropout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace safe_locomotion::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// splitmix64: a fast, well-mixed hash for per-pixel noise.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Uniform in [-1, 1) from a hash.
inline double signedUnit(std::uint64_t h) { return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0; }

// floor() without the library call (textures are evaluated per pixel).
inline std::int64_t cell(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return i - (static_cast<double>(i) > x ? 1 : 0);
}

enum class Texture { kPlain, kChecker, kStripes, kNoise, kDots };

Texture textureOf(const std::string& name) {
  if (name == "checker") return Texture::kChecker;
  if (name == "stripes") return Texture::kStripes;
  if (name == "noise") return Texture::kNoise;
  if (name == "dots") return Texture::kDots;
  return Texture::kPlain;
}

// Dominant axis of a local normal: textures are 2-D on the plane across it, so that faces never
// straddle a 3-D cell boundary.
inline int dominantAxis(const Eigen::Vector3f& n) {
  int axis = 0;
  if (std::abs(n.y()) > std::abs(n[axis])) axis = 1;
  if (std::abs(n.z()) > std::abs(n[axis])) axis = 2;
  return axis;
}

// Texture pattern in [-1, 1] at texture coordinates (u, v) = the local point's two coordinates
// across `axis` over texture_scale (the floor's are x and y, worked out without the generic path).
inline double pattern(Texture texture, double u, double v, int axis) {
  switch (texture) {
    case Texture::kPlain:
      return 0.0;
    case Texture::kChecker:
      return ((cell(u) + cell(v)) & 1) ? 1.0 : -1.0;
    case Texture::kStripes:
      return (cell(u + v) & 1) ? 1.0 : -1.0;
    case Texture::kDots: {
      const double du = u - static_cast<double>(cell(u)) - 0.5;
      const double dv = v - static_cast<double>(cell(v)) - 0.5;
      return du * du + dv * dv < 0.09 ? -1.0 : 0.3;
    }
    default:
      break;
  }
  // Noise: value noise on a grid of texture_scale cells, bilinearly blended.
  const std::int64_t iu = cell(u);
  const std::int64_t iv = cell(v);
  const double fu = u - static_cast<double>(iu);
  const double fv = v - static_cast<double>(iv);
  auto value = [&](std::int64_t x, std::int64_t y) {
    return signedUnit(mix((static_cast<std::uint64_t>(x) * 0x100000001B3ULL) ^ static_cast<std::uint64_t>(y) ^
                          (static_cast<std::uint64_t>(axis) << 60)));
  };
  const double top = value(iu, iv) * (1 - fu) + value(iu + 1, iv) * fu;
  const double bottom = value(iu, iv + 1) * (1 - fu) + value(iu + 1, iv + 1) * fu;
  return top * (1 - fv) + bottom * fv;
}

// Nearest entering hit of the ray o + t d (t > 0) with an axis-aligned box of half extents e;
// returns t (kInf for none) and the local normal.
inline double hitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& e, Eigen::Vector3d& n) {
  double t_near = -kInf;
  double t_far = kInf;
  int near_axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > e[i]) return kInf;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-e[i] - o[i]) * inv;
    double t1 = (e[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      near_axis = i;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return kInf;
  }
  if (t_near <= 0.0 || near_axis < 0) return kInf;  // behind, or the camera is inside
  n = Eigen::Vector3d::Zero();
  n[near_axis] = d[near_axis] > 0.0 ? -1.0 : 1.0;
  return t_near;
}

// Cylinder of radius r and half length hz along local z.
inline double hitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hz, Eigen::Vector3d& n) {
  double best = kInf;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > 0.0 && std::abs(o.z() + t * d.z()) <= hz) {
        best = t;
        n = Eigen::Vector3d(o.x() + t * d.x(), o.y() + t * d.y(), 0.0) / r;
      }
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    const double cap = d.z() > 0.0 ? -hz : hz;  // the cap facing the ray
    const double t = (cap - o.z()) / d.z();
    if (t > 0.0 && t < best) {
      const double x = o.x() + t * d.x();
      const double y = o.y() + t * d.y();
      if (x * x + y * y <= r * r) {
        best = t;
        n = Eigen::Vector3d(0.0, 0.0, cap > 0.0 ? 1.0 : -1.0);
      }
    }
  }
  return best;
}

inline double hitSphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, Eigen::Vector3d& n) {
  const double a = d.squaredNorm();
  const double b = o.dot(d);
  const double c = o.squaredNorm() - r * r;
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInf;
  const double t = (-b - std::sqrt(disc)) / a;
  if (t <= 0.0) return kInf;
  n = (o + t * d) / r;
  return t;
}

Eigen::Vector3d halfExtents(const ScenePrimitive& p) {
  switch (p.shape) {
    case scenario::Shape::kBox:
      return 0.5 * p.size;
    case scenario::Shape::kCylinder:
      return {p.size.x(), p.size.x(), 0.5 * p.size.z()};
    case scenario::Shape::kSphere:
      return Eigen::Vector3d::Constant(p.size.x());
  }
  return 0.5 * p.size;
}

}  // namespace

CameraIntrinsics intrinsicsFrom(const CameraConfig& config) {
  CameraIntrinsics k;
  k.width = config.width;
  k.height = config.height;
  k.fx = 0.5 * config.width / std::tan(0.5 * config.horizontal_fov);
  k.fy = k.fx;
  k.cx = 0.5 * (config.width - 1);
  k.cy = 0.5 * (config.height - 1);
  return k;
}

SceneView sceneViewOf(const scenario::Scenario& scenario) {
  SceneView view;
  std::map<std::string, int> index;
  for (const auto& [name, material] : scenario.materials) {
    if (material.label_id >= kRobotLabel) {  // 254 (robot) and 255 (no hit) are the cameras' own
      throw ConfigError("scenario '" + scenario.name + "': material '" + name + "' has label_id " +
                        std::to_string(material.label_id) + ", the cameras reserve 254 and 255");
    }
    index[name] = static_cast<int>(view.materials.size());
    view.materials.push_back(material);
  }
  const auto find = [&](const std::string& name) {
    const auto it = index.find(name);
    if (it == index.end()) throw ConfigError("scenario '" + scenario.name + "': unknown material '" + name + "'");
    return it->second;
  };
  view.floor_height = scenario.floor.height;
  view.floor_min = scenario.floor.center - 0.5 * scenario.floor.size;
  view.floor_max = scenario.floor.center + 0.5 * scenario.floor.size;
  view.floor_material = find(scenario.floor.material);
  for (const scenario::Object& object : scenario.objects) {
    view.primitives.push_back({object.shape, object.size, object.pose, find(object.material)});
  }
  return view;
}

RayCastCamera::RayCastCamera(const CameraConfig& config) : config_(config) {
  if (config.width <= 0 || config.height <= 0 || config.width > 8192 || config.height > 8192) {
    throw ConfigError("camera '" + config.name + "': width and height must be in 1..8192 [px]");
  }
  if (!(config.horizontal_fov > 0.0 && config.horizontal_fov < 3.0)) {
    throw ConfigError("camera '" + config.name + "': horizontal_fov must be in (0, 3) [rad]");
  }
  if (!(config.min_range >= 0.0 && config.max_range > config.min_range)) {
    throw ConfigError("camera '" + config.name + "': need 0 <= min_range < max_range [m]");
  }
  if (!(config.depth_noise >= 0.0 && config.rgb_noise >= 0.0)) {
    throw ConfigError("camera '" + config.name + "': noise must be >= 0");
  }
  if (!(config.depth_max_incidence >= 0.0 && config.depth_max_incidence <= 0.5 * M_PI)) {
    throw ConfigError("camera '" + config.name + "': depth_max_incidence must be in [0, pi/2] [rad]");
  }
  if (!(std::abs(config.depth_baseline) <= 1.0)) {
    throw ConfigError("camera '" + config.name + "': depth_baseline must be in [-1, 1] [m]");
  }
  if (!(config.depth_edge_jump >= 0.0 && config.depth_edge_jump <= 10.0)) {
    throw ConfigError("camera '" + config.name + "': depth_edge_jump must be in [0, 10]");
  }
  intrinsics_ = intrinsicsFrom(config);
  ray_x_.resize(config.width);
  ray_y_.resize(config.height);
  for (int u = 0; u < config.width; ++u) ray_x_[u] = (u - intrinsics_.cx) / intrinsics_.fx;
  for (int v = 0; v < config.height; ++v) ray_y_[v] = (v - intrinsics_.cy) / intrinsics_.fy;
}

void RayCastCamera::render(const SceneView& scene, const Eigen::Isometry3d& world_from_optical,
                           std::uint64_t noise_seed, CameraFrame& frame) const {
  const int w = intrinsics_.width;
  const int h = intrinsics_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  frame.intrinsics = intrinsics_;
  frame.world_from_optical = world_from_optical;
  frame.depth.resize(n);
  frame.rgb.resize(3 * n);
  frame.label.resize(n);

  // Per-pixel hit record: ray parameter (= depth), material (-1 = none), primitive (-1 = floor),
  // world normal of a primitive hit.
  t_hit_.assign(n, kInf);
  hit_material_.assign(n, -1);
  hit_primitive_.resize(n);
  hit_normal_.resize(n);

  const Eigen::Matrix3d& r = world_from_optical.linear();
  const Eigen::Vector3d o = world_from_optical.translation();

  // Floor: plane z = floor_height, bounded by the floor rectangle.
  if (o.z() > scene.floor_height) {
    const double dz_h = scene.floor_height - o.z();
    for (int v = 0; v < h; ++v) {
      const Eigen::Vector3d row = r.col(1) * ray_y_[v] + r.col(2);
      for (int u = 0; u < w; ++u) {
        const double dz = row.z() + r(2, 0) * ray_x_[u];
        if (dz >= -1e-12) continue;
        const double t = dz_h / dz;
        const double x = o.x() + t * (row.x() + r(0, 0) * ray_x_[u]);
        const double y = o.y() + t * (row.y() + r(1, 0) * ray_x_[u]);
        if (x < scene.floor_min.x() || x > scene.floor_max.x() || y < scene.floor_min.y() || y > scene.floor_max.y()) {
          continue;
        }
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        t_hit_[i] = t;
        hit_material_[i] = scene.floor_material;
        hit_primitive_[i] = -1;
        hit_normal_[i] = Eigen::Vector3f::UnitZ();
      }
    }
  }

  // Primitives, each inside its projected bounding rectangle.
  const Eigen::Matrix3d optical_from_world = r.transpose();
  for (std::size_t k = 0; k < scene.primitives.size(); ++k) {
    const ScenePrimitive& p = scene.primitives[k];
    const Eigen::Vector3d e = halfExtents(p);
    // The screen rectangle of the bounding box's part in front of the camera: its corners there and,
    // for a box that reaches behind the camera (the robot's own links), where its edges cross the
    // near plane z = kNear. What lies nearer projects outside the image unless it is within ~1 mm
    // of the optical axis.
    constexpr double kNear = 1e-3;  // [m]
    std::array<Eigen::Vector3d, 8> pc;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1) ? e.x() : -e.x(), (c & 2) ? e.y() : -e.y(), (c & 4) ? e.z() : -e.z());
      pc[static_cast<std::size_t>(c)] = optical_from_world * (p.pose * corner - o);
    }
    double pu0 = kInf, pu1 = -kInf, pv0 = kInf, pv1 = -kInf;
    bool in_front = false;
    const auto include = [&](const Eigen::Vector3d& q) {
      const double pu = intrinsics_.fx * q.x() / q.z() + intrinsics_.cx;
      const double pv = intrinsics_.fy * q.y() / q.z() + intrinsics_.cy;
      pu0 = std::min(pu0, pu), pu1 = std::max(pu1, pu), pv0 = std::min(pv0, pv), pv1 = std::max(pv1, pv);
    };
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d& a = pc[static_cast<std::size_t>(c)];
      if (a.z() > kNear) {
        in_front = true;
        include(a);
      }
      for (int bit = 1; bit < 8; bit <<= 1) {  // each of the 12 edges once, from its lower corner
        if (c & bit) continue;
        const Eigen::Vector3d& b = pc[static_cast<std::size_t>(c | bit)];
        if ((a.z() > kNear) == (b.z() > kNear)) continue;
        include(a + (b - a) * ((kNear - a.z()) / (b.z() - a.z())));
      }
    }
    if (!in_front) continue;
    // Clamped in floating point first: a crossing near the optical plane projects very far.
    int u0 = static_cast<int>(std::floor(std::max(pu0, -1.0)));
    int u1 = static_cast<int>(std::ceil(std::min(pu1, static_cast<double>(w))));
    int v0 = static_cast<int>(std::floor(std::max(pv0, -1.0)));
    int v1 = static_cast<int>(std::ceil(std::min(pv1, static_cast<double>(h))));
    u0 = std::max(u0, 0), v0 = std::max(v0, 0), u1 = std::min(u1, w - 1), v1 = std::min(v1, h - 1);
    if (u0 > u1 || v0 > v1) continue;

    const Eigen::Matrix3d a = p.pose.linear().transpose() * r;  // optical ray -> primitive frame
    const Eigen::Vector3d ol = p.pose.linear().transpose() * (o - p.pose.translation());
    const Eigen::Matrix3f to_world = p.pose.linear().cast<float>();
    for (int v = v0; v <= v1; ++v) {
      const Eigen::Vector3d row = a.col(1) * ray_y_[v] + a.col(2);
      for (int u = u0; u <= u1; ++u) {
        const Eigen::Vector3d dl = row + a.col(0) * ray_x_[u];
        Eigen::Vector3d normal;
        double t = kInf;
        switch (p.shape) {
          case scenario::Shape::kBox:
            t = hitBox(ol, dl, e, normal);
            break;
          case scenario::Shape::kCylinder:
            t = hitCylinder(ol, dl, p.size.x(), 0.5 * p.size.z(), normal);
            break;
          case scenario::Shape::kSphere:
            t = hitSphere(ol, dl, p.size.x(), normal);
            break;
        }
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (t < t_hit_[i]) {
          t_hit_[i] = t;
          hit_material_[i] = p.material;
          hit_primitive_[i] = static_cast<int>(k);
          hit_normal_[i] = to_world * normal.cast<float>();
        }
      }
    }
  }

  detail::DepthHits hits;
  hits.width = w, hits.height = h;
  hits.t = &t_hit_, hits.normal = &hit_normal_;
  hits.ray_x = &ray_x_, hits.ray_y = &ray_y_;
  hits.world_from_optical = r;
  detail::findMissingDepth(config_, hits, depth_missing_);

  // Shading: Lambert with the scene's light, texture in the surface's own frame, bounded noise.
  struct Look {
    Texture texture;
    double inv_scale, contrast;  ///< 1 / texture_scale [1/m]
    Eigen::Vector3d color;
    std::uint8_t label;
  };
  std::vector<Look> looks;
  for (const scenario::Material& m : scene.materials) {
    const double inv_scale = m.appearance.texture_scale > 0.0 ? 1.0 / m.appearance.texture_scale : 0.0;
    looks.push_back({textureOf(m.appearance.texture), inv_scale, m.appearance.texture_contrast, m.appearance.color,
                     m.label_id});
  }
  std::vector<Eigen::Isometry3d> local_from_world;
  std::vector<Eigen::Matrix3f> local_rotation;
  for (const ScenePrimitive& p : scene.primitives) {
    local_from_world.push_back(p.pose.inverse());
    local_rotation.push_back(local_from_world.back().linear().cast<float>());
  }
  const Eigen::Vector3f light = scene.lighting.direction.cast<float>().normalized();
  const double ambient = scene.lighting.ambient;
  const double diffuse = scene.lighting.diffuse;
  const double floor_shade = ambient + diffuse * std::max(0.0f, light.z());
  const double sqrt3 = std::sqrt(3.0);
  const double noise_scale = config_.rgb_noise * sqrt3;
  const float no_depth = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < h; ++v) {
    const Eigen::Vector3d row = r.col(1) * ray_y_[v] + r.col(2);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      std::uint8_t* px = &frame.rgb[3 * i];
      if (hit_material_[i] < 0) {  // background: a dim grey-blue
        px[0] = 90, px[1] = 100, px[2] = 120;
        frame.depth[i] = no_depth;
        frame.label[i] = kNoLabel;
        continue;
      }
      const Look& look = looks[hit_material_[i]];
      frame.label[i] = look.label;
      const double t = t_hit_[i];
      const std::uint64_t hash = mix(noise_seed ^ (i * 0xD1B54A32D192ED03ULL));
      if (t >= config_.min_range && t <= config_.max_range && !depth_missing_[i]) {
        const double sigma = config_.depth_noise * t * t;
        frame.depth[i] = static_cast<float>(t + sqrt3 * sigma * signedUnit(hash));  // uniform noise of std sigma
      } else {
        frame.depth[i] = no_depth;
      }
      const Eigen::Vector3d world_point = o + t * (row + r.col(0) * ray_x_[u]);
      const int k = hit_primitive_[i];
      double shade = floor_shade;
      double texture = 1.0;
      if (look.texture != Texture::kPlain || k >= 0) {
        if (k >= 0) {
          const Eigen::Vector3f& nw = hit_normal_[i];
          shade = ambient + diffuse * std::max(0.0f, nw.dot(light));
          if (look.texture != Texture::kPlain) {
            const int axis = dominantAxis(local_rotation[k] * nw);
            const Eigen::Vector3d p = local_from_world[k] * world_point;
            texture += look.contrast * pattern(look.texture, p[(axis + 1) % 3] * look.inv_scale,
                                               p[(axis + 2) % 3] * look.inv_scale, axis);
          }
        } else {
          texture += look.contrast *
                     pattern(look.texture, world_point.x() * look.inv_scale, world_point.y() * look.inv_scale, 2);
        }
      }
      const double gain = shade * texture;
      const std::uint64_t noise_hash = mix(hash);
      for (int c = 0; c < 3; ++c) {
        // Three 21-bit slices of one hash: independent enough for pixel noise.
        const double slice = static_cast<double>((noise_hash >> (21 * c)) & 0x1FFFFF);
        const double noise = noise_scale * (slice * (2.0 / 2097152.0) - 1.0);
        const double value = look.color[c] * gain + noise;
        px[c] = static_cast<std::uint8_t>(std::clamp(value, 0.0, 1.0) * 255.0 + 0.5);
      }
    }
  }
}

}  // namespace safe_locomotion::sim
