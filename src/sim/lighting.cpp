#include "horopter/sim/lighting.hpp"

#include <string>

#include "horopter/error.hpp"

namespace horopter::sim {

std::vector<LightState> Lighting::at(double t) const {
  std::vector<LightState> out;
  if (lights.empty()) {
    if (!(direction.norm() > 0)) throw InvalidArgument("Lighting::at: the light direction is zero");
    out.push_back(LightState{Light::Kind::Directional, direction.normalized(), diffuse, {1, 0, 0}});
    return out;
  }
  if (lights.size() > 8)
    throw InvalidArgument("Lighting::at: at most 8 lights", {}, std::to_string(lights.size()));
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const Light& L = lights[l];
    if (L.keys.empty()) throw InvalidArgument("Lighting::at: a light has no keyframes", {}, std::to_string(l));
    const std::array<double, 4> v = interpolate_keys<4>(
        L.keys.size(), [&](std::size_t i) { return L.keys[i].t; },
        [&](std::size_t i) {
          const LightKey& k = L.keys[i];
          return std::array<double, 4>{k.vector.x(), k.vector.y(), k.vector.z(), k.intensity};
        },
        t, L.interpolation);
    LightState s;
    s.kind = L.kind;
    s.vector = Eigen::Vector3d(v[0], v[1], v[2]);
    if (L.kind == Light::Kind::Directional) {
      if (!(s.vector.norm() > 1e-12)) throw InvalidArgument("Lighting::at: a light direction is zero", {}, std::to_string(l));
      s.vector.normalize();
    }
    s.intensity = v[3];
    s.attenuation = L.attenuation;
    out.push_back(s);
  }
  return out;
}

}  // namespace horopter::sim
