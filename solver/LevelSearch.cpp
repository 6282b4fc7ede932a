#include "LevelSearch.hpp"

#include <cmath>

namespace slosh6 {

LevelFill levelForVolume(const std::function<double(double)>& fillAt, double volume, double start,
                         double slope, std::array<double, 2> bracket, double tolerance,
                         int maxFills) {
  LevelFill at{start, fillAt(start), 1};
  while (at.fills < maxFills) {
    const double miss = at.filled - volume;
    (miss < 0.0 ? bracket[0] : bracket[1]) = at.level;
    const bool sloped = slope > 0.0;
    const double step = sloped ? -miss / slope : 0.0;
    if ((sloped && std::abs(step) <= tolerance) || bracket[1] - bracket[0] <= tolerance) break;
    double next = at.level + step;
    if (!sloped || next <= bracket[0] || next >= bracket[1]) next = 0.5 * (bracket[0] + bracket[1]);
    const LevelFill was = at;
    at = {next, fillAt(next), was.fills + 1};
    const double rise = (at.filled - was.filled) / (at.level - was.level);
    if (rise > 0.0) slope = rise;
  }
  return at;
}

}  // namespace slosh6
