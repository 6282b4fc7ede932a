#include "FaceDensity.hpp"

#include <algorithm>

namespace slosh6 {
void computeFaceDensities(const GhostedField& c, const FluidPair& fluids, const IndexBox& box,
                          FaceFields& rhoFace) {
  const Array3<const double> cv = c.view();
  for (int d = 0; d < 3; ++d) {
    Array3<double> out = rhoFace[static_cast<std::size_t>(d)].view();
    forEachCell(box, [&](int i, int j, int k) {
      const double cl = std::clamp(cv.shifted(i, j, k, d, -1), 0.0, 1.0);
      const double cr = std::clamp(cv(i, j, k), 0.0, 1.0);
      out(i, j, k) = fluids.density(faceLiquidFraction(cl, cr));
    });
  }
}

}  // namespace slosh6
