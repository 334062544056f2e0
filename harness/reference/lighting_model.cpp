#include "reference/lighting_model.hpp"

namespace glint {

glm::dvec3 shade(const Scene& scene, const Formulation& f, const glm::dvec3& p, const glm::dvec3& n,
                 const glm::dvec3& camera) {
    const ModelInputs<double> in = model_inputs<double>(scene);
    return compose(in, f.composition, term_sample(in, f.geometry, SurfacePoint<double>{p, p, n, camera}));
}

}  // namespace glint
