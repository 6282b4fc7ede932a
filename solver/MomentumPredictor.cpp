#include "MomentumPredictor.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "core/Errors.hpp"

namespace slosh6 {
namespace {

/// van Leer's harmonic slope limiter.
inline double vanLeer(double a, double b) {
  return a * b > 0.0 ? 2.0 * a * b / (a + b) : 0.0;
}

/// MUSCL face value from the donor cell: phi_D + slope/2.
inline double muscl(double upstream, double donor, double downstream) {
  return donor + 0.5 * vanLeer(donor - upstream, downstream - donor);
}

/// Harmonic means of the viscosities of the fluid cells around the cell edges: across an
/// interface the shear stress is continuous, so the thinner fluid governs (and an edge
/// touching liquid does not lend the liquid's viscosity to a gas face, which would make the
/// explicit limit collapse). Solid cells carry no viscosity of their own and are left out,
/// so that a wall shears the fluid next to it with that fluid's viscosity. Computed once per
/// step for the three orientations of edges (each edge serves the shear stress of two
/// velocity components, on both sides).
class EdgeViscosities {
 public:
  EdgeViscosities(const FlowFields& f, const IndexBox& owned)
      : region_(owned.grown(1)),
        edges_{Field3<double>(region_), Field3<double>(region_), Field3<double>(region_)} {
    const IndexBox cells = owned.grown(2);
    Field3<double> inverse(cells);  // 1/mu in fluid cells, 0 in solid ones
    Field3<double> fluid(cells);
    forEachCell(cells, [&](int i, int j, int k) {
      const bool open = f.volume(i, j, k) > 0.0;
      inverse(i, j, k) = open ? 1.0 / f.mu(i, j, k) : 0.0;
      fluid(i, j, k) = open ? 1.0 : 0.0;
    });
    for (int d = 0; d < 3; ++d) {
      const int e = (d + 1) % 3;
      Field3<double>& edge = edges_[static_cast<std::size_t>(3 - d - e)];
      const std::array<int, 3> sd = unitOffset(d), se = unitOffset(e);
      forEachCell(region_, [&](int i, int j, int k) {
        double sum = 0.0, count = 0.0;
        for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}}) {
          const int x = i - a * sd[0] - b * se[0], y = j - a * sd[1] - b * se[1],
                    z = k - a * sd[2] - b * se[2];
          sum += inverse(x, y, z);
          count += fluid(x, y, z);
        }
        edge(i, j, k) = count > 0.0 ? count / sum : 0.0;
      });
    }
  }
  /// Viscosity on the edge shared by the cells x, x - e_d, x + e_e and x - e_d + e_e
  /// (d != e); stored at the cell of that set with the higher index along both axes.
  [[nodiscard]] double at(int d, int e, int i, int j, int k) const {
    const std::array<int, 3> se = unitOffset(e);
    return edges_[static_cast<std::size_t>(3 - d - e)](i + se[0], j + se[1], k + se[2]);
  }

 private:
  IndexBox region_;
  std::array<Field3<double>, 3> edges_;
};

/// Mass and momentum transported through the faces of one control volume, per unit area
/// and time, summed as out minus in.
struct Transport {
  double mass = 0.0;
  double momentum = 0.0;
};

/// Offsets of a face (i, j, k) moved by a along axis p and b along axis q.
struct Face {
  int i, j, k;
  [[nodiscard]] Face moved(int axis, int step) const {
    return {i + (axis == 0 ? step : 0), j + (axis == 1 ? step : 0), k + (axis == 2 ? step : 0)};
  }
};

class FaceStencil {
 public:
  /// rhoBefore: the cell densities at the start of the step (the control volumes' mass).
  FaceStencil(const FlowFields& f, const GhostedField& rhoBefore, const EdgeViscosities& edges,
              int d)
      : f_(f), rho0_(rhoBefore), edges_(edges), d_(d) {}

  [[nodiscard]] double u(int comp, const Face& x) const {
    return f_.u[static_cast<std::size_t>(comp)](x.i, x.j, x.k);
  }
  [[nodiscard]] double mu(const Face& x) const { return f_.mu(x.i, x.j, x.k); }
  /// Density of the control volume of face x at the start of the step.
  [[nodiscard]] double rhoBefore(const Face& x) const {
    return faceDensity(rho0_, d_, x.i, x.j, x.k);
  }

  /// Mass and momentum through the face between control volumes a and b (a the lower
  /// along `axis`): mass flux U rho_donor, momentum flux U rho_donor phi with phi the
  /// MUSCL velocity from a's and b's side.
  [[nodiscard]] Transport flux(double advecting, const Face& a, const Face& b, int axis) const {
    const bool forward = advecting > 0.0;
    const double phi = forward ? muscl(u(d_, a.moved(axis, -1)), u(d_, a), u(d_, b))
                               : muscl(u(d_, b.moved(axis, 1)), u(d_, b), u(d_, a));
    const double mass = advecting * rhoBefore(forward ? a : b);
    return {mass, mass * phi};
  }

  /// div(rho u) and div(rho u u_d) on the face-centred control volume of face F.
  [[nodiscard]] Transport divergence(const Face& F, double h) const {
    Transport sum;
    const auto add = [&](const Transport& high, const Transport& low) {
      sum.mass += high.mass - low.mass;
      sum.momentum += high.momentum - low.momentum;
    };
    for (int e = 0; e < 3; ++e) {
      if (e == d_) {
        const double high = 0.5 * (u(d_, F) + u(d_, F.moved(d_, 1)));
        const double low = 0.5 * (u(d_, F.moved(d_, -1)) + u(d_, F));
        add(flux(high, F, F.moved(d_, 1), d_), flux(low, F.moved(d_, -1), F, d_));
      } else {
        const Face left = F.moved(d_, -1);  // the e-faces of the cells on either side of F
        const double high = 0.5 * (u(e, F.moved(e, 1)) + u(e, left.moved(e, 1)));
        const double low = 0.5 * (u(e, F) + u(e, left));
        add(flux(high, F, F.moved(e, 1), e), flux(low, F.moved(e, -1), F, e));
      }
    }
    return {sum.mass / h, sum.momentum / h};
  }

  /// Velocity after transport alone: (rho^n u^n - dt div(rho u u)) / (rho^n - dt div(rho u)).
  [[nodiscard]] double transported(const Face& F, double h, double dt) const {
    const Transport div = divergence(F, h);
    const double rho = rhoBefore(F);
    const double mass = rho - dt * div.mass;
    if (!(mass > 0.0)) {
      throw DivergenceError(
          "momentum transport: a control volume lost all its mass in one step (Courant "
          "number too large for the donor-cell mass flux)");
    }
    return (rho * u(d_, F) - dt * div.momentum) / mass;
  }

  /// div(tau)_d on the control volume of face F (not yet divided by rho_f).
  [[nodiscard]] double viscous(const Face& F, double h) const {
    const Face left = F.moved(d_, -1);
    const double tauR = 2.0 * mu(F) * (u(d_, F.moved(d_, 1)) - u(d_, F)) / h;
    const double tauL = 2.0 * mu(left) * (u(d_, F) - u(d_, left)) / h;
    double sum = tauR - tauL;
    for (int e = 0; e < 3; ++e) {
      if (e == d_) continue;
      const Face up = F.moved(e, 1), leftUp = left.moved(e, 1);
      const Face down = F.moved(e, -1);
      const double muHigh = edges_.at(d_, e, F.i, F.j, F.k);
      const double muLow = edges_.at(d_, e, down.i, down.j, down.k);
      const double tauHigh = muHigh * ((u(d_, up) - u(d_, F)) + (u(e, up) - u(e, leftUp))) / h;
      const double tauLow = muLow * ((u(d_, F) - u(d_, down)) + (u(e, F) - u(e, left))) / h;
      sum += tauHigh - tauLow;
    }
    return sum / h;
  }

  /// Velocity vector at face F (the other components averaged from four faces).
  [[nodiscard]] Vec3 velocity(const Face& F) const {
    Vec3 v;
    const Face left = F.moved(d_, -1);
    for (int e = 0; e < 3; ++e) {
      v[e] = e == d_ ? u(d_, F)
                     : 0.25 * (u(e, F) + u(e, F.moved(e, 1)) + u(e, left) + u(e, left.moved(e, 1)));
    }
    return v;
  }

 private:
  const FlowFields& f_;
  const GhostedField& rho0_;
  const EdgeViscosities& edges_;
  int d_;
};

}  // namespace

void predictMomentum(const FlowFields& fields, const UniformGrid& grid, const IndexBox& owned,
                     const PredictorInputs& in, FaceFields& uStar) {
  const double h = grid.h;
  const Vec3& f = in.kinematics.specificForce;
  const Vec3& w = in.kinematics.omega;
  const Vec3& wdot = in.kinematics.omegaDot;
  const EdgeViscosities edges(fields, owned);
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const FaceStencil s(fields, in.densityBefore != nullptr ? *in.densityBefore : fields.rho, edges,
                        d);
    const Array3<const double> aperture = fields.aperture[ud].view();
    Array3<double> out = uStar[ud].view();
    forEachCell(owned, [&](int i, int j, int k) {
      if (!(aperture(i, j, k) > 0.0)) {
        out(i, j, k) = 0.0;
        return;
      }
      const Face F{i, j, k};
      const double rhoF = faceDensity(fields.rho, d, i, j, k);
      const Vec3 x = grid.faceCentre(d, i, j, k);
      const Vec3 body = -f - wdot.cross(x) - w.cross(w.cross(x)) - 2.0 * w.cross(s.velocity(F));
      const double cL = fields.c.view().shifted(i, j, k, d, -1), cR = fields.c(i, j, k);
      double tension = 0.0;
      if (cR != cL) {
        const double kL = fields.kappa.view().shifted(i, j, k, d, -1), kR = fields.kappa(i, j, k);
        const double kappaF = (kL != 0.0 && kR != 0.0) ? 0.5 * (kL + kR) : kL + kR;
        tension = in.surfaceTension * kappaF * (cR - cL) / h / rhoF;
      }
      out(i, j, k) =
          s.transported(F, h, in.dt) + in.dt * (s.viscous(F, h) / rhoF + body[d] + tension);
    });
  }
}

}  // namespace slosh6
