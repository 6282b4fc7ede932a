#include "FaceDensity.hpp"

#include <algorithm>

namespace slosh6 {
void computeFaceDensities(const GhostedField& c, const FluidPair& fluids, const IndexBox& box,
                          FaceFields& rhoFace, FaceFields& weightFace) {
  const IndexBox& block = c.field().box();
  const double* cv = c.field().values().data();
  for (int d = 0; d < 3; ++d) {
    double* inertia = rhoFace[static_cast<std::size_t>(d)].field().values().data();
    double* weight = weightFace[static_cast<std::size_t>(d)].field().values().data();
    const std::ptrdiff_t low = block.stride(d);
    for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
      for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
        const std::ptrdiff_t row = block.linearIndex(box.start[0], j, k);
        for (std::ptrdiff_t n = row; n < row + box.size[0]; ++n) {
          const double cl = std::clamp(cv[n - low], 0.0, 1.0), cr = std::clamp(cv[n], 0.0, 1.0);
          inertia[n] = fluids.density(0.5 * (cl + cr));
          weight[n] = fluids.density(faceWeightFraction(cl, cr));
        }
      }
    }
  }
}

IndexBox faceDensityRegion(const TankDomain& domain) {
  return domain.owned().grown(2);
}

}  // namespace slosh6
