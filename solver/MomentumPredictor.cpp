#include "MomentumPredictor.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <utility>

#include "WallLayers.hpp"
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
  /// storage: the scratch's arrays, (re)sized here; every value is written.
  EdgeViscosities(const FlowFields& f, const IndexBox& owned, PredictorScratch& storage)
      : region_(owned.grown(1)), edges_(storage.edgeViscosity) {
    const IndexBox cells = owned.grown(2);
    Field3<double>& inverse = sized(storage.inverseViscosity, cells);  // 1/mu, 0 in solids
    Field3<double>& fluid = sized(storage.fluid, cells);
    for (Field3<double>& edge : edges_) sized(edge, region_);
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
  /// Edges of the orientation normal to the plane of axes d and e (d != e); the viscosity
  /// on the edge shared by the cells x, x - e_d, x + e_e and x - e_d + e_e is stored at
  /// x + e_e (the cell of that set with the higher index along both axes).
  [[nodiscard]] const double* plane(int d, int e) const {
    return edges_[static_cast<std::size_t>(3 - d - e)].values().data();
  }
  [[nodiscard]] const IndexBox& region() const { return region_; }

 private:
  static Field3<double>& sized(Field3<double>& field, const IndexBox& box) {
    if (field.box().start != box.start || field.box().size != box.size) field = Field3<double>(box);
    return field;
  }

  IndexBox region_;
  std::array<Field3<double>, 3>& edges_;
};

/// Mass and momentum transported through the faces of one control volume, per unit area
/// and time, summed as out minus in.
struct Transport {
  double mass = 0.0;
  double momentum = 0.0;
};

/// The momentum stencils of the faces normal to axis d. Faces are named by the linear
/// index n of their cell on the ghosted box that every flow field shares.
class FaceStencil {
 public:
  /// rhoBefore: the face densities at the start of the step (the control volumes' mass).
  FaceStencil(const FlowFields& f, const FaceFields& rhoBefore, const EdgeViscosities& edges, int d)
      : box_(f.rho.field().box()),
        step_{box_.stride(0), box_.stride(1), box_.stride(2)},
        u_{data(f.u[0]), data(f.u[1]), data(f.u[2])},
        mu_(data(f.mu)),
        rho0_(data(rhoBefore[static_cast<std::size_t>(d)])),
        edges_(edges),
        d_(d) {}

  [[nodiscard]] const IndexBox& box() const { return box_; }

  /// Velocity component `axis` on the face between control volumes F and F + e_axis: the
  /// mean of the two faces of the staggered grid that it lies between.
  [[nodiscard]] double advectingVelocity(std::ptrdiff_t F, int axis) const {
    const std::ptrdiff_t se = step(axis);
    if (axis == d_) return 0.5 * (u_[d_][F] + u_[d_][F + se]);
    const double* ue = u_[axis];
    const std::ptrdiff_t left = F - step(d_);  // the e-faces of the cells on either side of F
    return 0.5 * (ue[F + se] + ue[left + se]);
  }

  /// Mass and momentum through the face between control volumes a and b = a + e_axis:
  /// mass flux U rho_donor, momentum flux U rho_donor phi with phi the MUSCL velocity from
  /// a's and b's side.
  [[nodiscard]] Transport flux(double advecting, std::ptrdiff_t a, int axis) const {
    const std::ptrdiff_t b = a + step(axis);
    const double* ud = u_[d_];
    const bool forward = advecting > 0.0;
    const double phi =
        forward ? muscl(ud[a - step(axis)], ud[a], ud[b]) : muscl(ud[b + step(axis)], ud[b], ud[a]);
    const double mass = advecting * rhoBefore(forward ? a : b);
    return {mass, mass * phi};
  }

  /// div(rho u) and div(rho u u_d) times h on the face-centred control volumes of the
  /// owned faces, into mass[F] and momentum[F]: each flux through a face between two
  /// control volumes is computed once (the high face of one is the low face of the next),
  /// summed as out minus in axis by axis; fluxMass and fluxMomentum are scratch space on
  /// the same indexing.
  void transportDivergence(const IndexBox& owned, double* mass, double* momentum, double* fluxMass,
                           double* fluxMomentum) const {
    for (int e = 0; e < 3; ++e) {
      const std::ptrdiff_t se = step(e);
      IndexBox faces = owned;  // the owned control volumes' high faces and the low ones below
      --faces.start[static_cast<std::size_t>(e)];
      ++faces.size[static_cast<std::size_t>(e)];
      forEachCell(faces, [&](int i, int j, int k) {
        const std::ptrdiff_t F = box_.linearIndex(i, j, k);
        const Transport t = flux(advectingVelocity(F, e), F, e);
        fluxMass[F] = t.mass;
        fluxMomentum[F] = t.momentum;
      });
      forEachCell(owned, [&](int i, int j, int k) {
        const std::ptrdiff_t F = box_.linearIndex(i, j, k);
        const double dm = fluxMass[F] - fluxMass[F - se];
        const double dp = fluxMomentum[F] - fluxMomentum[F - se];
        mass[F] = e == 0 ? dm : mass[F] + dm;
        momentum[F] = e == 0 ? dp : momentum[F] + dp;
      });
    }
  }

  /// Velocity after transport alone: (rho^n u^n - dt div(rho u u)) / (rho^n - dt div(rho u)),
  /// from the divergences times h of transportDivergence.
  [[nodiscard]] double transported(std::ptrdiff_t F, double massH, double momentumH, double h,
                                   double dt) const {
    const double rho = rhoBefore(F);
    const double mass = rho - dt * (massH / h);
    if (!(mass > 0.0)) {
      throw DivergenceError(
          "momentum transport: a control volume lost all its mass in one step (Courant "
          "number too large for the donor-cell mass flux)");
    }
    return (rho * u_[d_][F] - dt * (momentumH / h)) / mass;
  }

  /// div(tau)_d on the control volume of face F (not yet divided by rho_f); edge: the
  /// index of F's cell in the edge viscosities' region.
  [[nodiscard]] double viscous(std::ptrdiff_t F, std::ptrdiff_t edge, double h) const {
    const double* ud = u_[d_];
    const std::ptrdiff_t sd = step(d_);
    const std::ptrdiff_t left = F - sd;
    const double tauR = 2.0 * mu_[F] * (ud[F + sd] - ud[F]) / h;
    const double tauL = 2.0 * mu_[left] * (ud[F] - ud[left]) / h;
    double sum = tauR - tauL;
    for (int e = 0; e < 3; ++e) {
      if (e == d_) continue;
      const double* ue = u_[e];
      const std::ptrdiff_t se = step(e);
      const std::ptrdiff_t up = F + se, leftUp = left + se, down = F - se;
      const double* mu = edges_.plane(d_, e);
      const double muHigh = mu[edge + edges_.region().stride(e)];
      const double muLow = mu[edge];
      const double tauHigh = muHigh * ((ud[up] - ud[F]) + (ue[up] - ue[leftUp])) / h;
      const double tauLow = muLow * ((ud[F] - ud[down]) + (ue[F] - ue[left])) / h;
      sum += tauHigh - tauLow;
    }
    return sum / h;
  }

  /// Velocity component e != d at face F, averaged from the four e-faces around it.
  [[nodiscard]] double crossVelocity(std::ptrdiff_t F, int e) const {
    const double* ue = u_[e];
    const std::ptrdiff_t se = step(e), left = F - step(d_);
    return 0.25 * (ue[F] + ue[F + se] + ue[left] + ue[left + se]);
  }

 private:
  static const double* data(const GhostedField& g) { return g.field().values().data(); }
  [[nodiscard]] std::ptrdiff_t step(int axis) const {
    return step_[static_cast<std::size_t>(axis)];
  }
  /// Density of the control volume of face n at the start of the step.
  [[nodiscard]] double rhoBefore(std::ptrdiff_t n) const { return rho0_[n]; }

  IndexBox box_;  ///< of every flow field (the domain's ghosted box)
  std::array<std::ptrdiff_t, 3> step_;
  std::array<const double*, 3> u_;
  const double* mu_;
  const double* rho0_;
  const EdgeViscosities& edges_;
  int d_;
};

/// Replace the stencil's shear at the wall edges of the faces normal to d by the wall
/// layers' (WallLayers.hpp), and add the opposite forces to the layers' wall loads.
void applyWallLayers(const FlowFields& f, const UniformGrid& grid, const EdgeViscosities& edges,
                     int d, double dt, WallLayers& layers, const Array3<double>& out) {
  const double h = grid.h;
  const auto ud = static_cast<std::size_t>(d);
  const Array3<const double> u = f.u[ud].view();
  const Array3<const double> rho = f.rhoFace[ud].view();
  const std::vector<WallLayers::Edge>& list = layers.edges(d);
  WallLoads& loads = layers.loads();
  for (std::size_t n = 0; n < list.size(); ++n) {
    const WallLayers::Edge& edge = list[n];
    const auto [i, j, k] = edge.face;
    std::ptrdiff_t at = edges.region().linearIndex(i, j, k);
    if (edge.side > 0) at += edges.region().stride(edge.across);
    const double mu = edges.plane(d, edge.across)[at];
    if (!(mu > 0.0)) continue;
    const double rhoF = rho(i, j, k), outer = u(i, j, k);
    const double strain = layers.advance(d, n, outer, mu / rhoF, dt);
    out(i, j, k) += dt * mu * (outer / h - strain) / (rhoF * h);
    Vec3 x = grid.faceCentre(d, i, j, k);
    x[edge.across] += 0.5 * edge.side * h;
    Vec3 force = Vec3::Zero();
    force[d] = mu * strain * h * h;
    loads.force += force;
    loads.moment += x.cross(force);
  }
}

}  // namespace

void predictMomentum(const FlowFields& fields, const UniformGrid& grid, const IndexBox& owned,
                     const PredictorInputs& in, FaceFields& uStar) {
  const double h = grid.h;
  const Vec3& f = in.kinematics.specificForce;
  const Vec3& w = in.kinematics.omega;
  const Vec3& wdot = in.kinematics.omegaDot;
  PredictorScratch local;
  PredictorScratch& scratch = in.scratch != nullptr ? *in.scratch : local;
  const EdgeViscosities edges(fields, owned, scratch);
  // Transport divergences of the owned faces, on the ghosted box's indexing.
  const std::size_t ghosted = fields.rho.field().box().count();
  for (std::vector<double>* v :
       {&scratch.divMass, &scratch.divMomentum, &scratch.fluxMass, &scratch.fluxMomentum}) {
    if (v->size() != ghosted) v->assign(ghosted, 0.0);
  }
  double* divMass = scratch.divMass.data();
  double* divMomentum = scratch.divMomentum.data();
  if (in.wallLayers != nullptr) in.wallLayers->loads() = {};
  const bool rotating = w.squaredNorm() > 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const int a = (d + 1) % 3, b = (d + 2) % 3;  // the axes across d, cyclic
    const FaceStencil s(fields, in.densityBefore != nullptr ? *in.densityBefore : fields.rhoFace,
                        edges, d);
    const Array3<const double> aperture = fields.aperture[ud].view();
    Array3<double> out = uStar[ud].view();
    s.transportDivergence(owned, divMass, divMomentum, scratch.fluxMass.data(),
                          scratch.fluxMomentum.data());
    forEachCell(owned, [&](int i, int j, int k) {
      if (!(aperture(i, j, k) > 0.0)) {
        out(i, j, k) = 0.0;
        return;
      }
      const std::ptrdiff_t F = s.box().linearIndex(i, j, k);
      const double rhoF = fields.rhoFace[ud](i, j, k);
      const Vec3 x = grid.faceCentre(d, i, j, k);
      // The potential part (-f - omega x (omega x x)) acts on the face's weight density,
      // the Euler and Coriolis terms on its inertia (FaceDensity.hpp).
      const double weight = fields.weightFace[ud](i, j, k) / rhoF;
      // Component d alone; (w x v)_d = w_a v_b - w_b v_a needs the two other components.
      double body = weight * (-f[d] - w.cross(w.cross(x))[d]) - wdot.cross(x)[d];
      if (rotating) body -= 2.0 * (w[a] * s.crossVelocity(F, b) - w[b] * s.crossVelocity(F, a));
      const double cL = fields.c.view().shifted(i, j, k, d, -1), cR = fields.c(i, j, k);
      double tension = 0.0;
      if (cR != cL) {
        const double kL = fields.kappa.view().shifted(i, j, k, d, -1), kR = fields.kappa(i, j, k);
        const double kappaF = (kL != 0.0 && kR != 0.0) ? 0.5 * (kL + kR) : kL + kR;
        tension = in.surfaceTension * kappaF * (cR - cL) / h / rhoF;
      }
      const std::ptrdiff_t edge = edges.region().linearIndex(i, j, k);
      out(i, j, k) = s.transported(F, divMass[F], divMomentum[F], h, in.dt) +
                     in.dt * (s.viscous(F, edge, h) / rhoF + body + tension);
    });
    if (in.wallLayers != nullptr)
      applyWallLayers(fields, grid, edges, d, in.dt, *in.wallLayers, out);
  }
}

}  // namespace slosh6
