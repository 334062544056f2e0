#include "reference/lighting_terms.hpp"

namespace glint {

glm::dvec3 light_vector(const Light& light, const glm::dvec3& p) {
    return light_vector<double>(light.type, light.type == LightType::point ? light.position : light.direction, p);
}

}  // namespace glint
