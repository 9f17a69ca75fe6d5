// dem/integrator.cc
#include "dem/integrator.h"

namespace dem {

void Integrator::Init(IntegratorType type, double gear_c0, std::size_t n) {
  type_ = type;
  c_[0] = gear_c0;
  for (auto* v : StateArrays()) v->assign(n, 0.0);
  if (type_ == IntegratorType::kGear5) {
    for (auto* v : {&hx_, &hy_, &hphi_}) v->clear();
  } else {
    for (auto* v : {&bx_, &by_, &bphi_, &cx_, &cy_, &cphi_, &ex_, &ey_, &ephi_, &dx_, &dy_, &dphi_})
      v->clear();
  }
}

std::vector<std::vector<double>*> Integrator::StateArrays() {
  return {&ax_,
          &ay_,
          &aphi_,
          &bx_,
          &by_,
          &bphi_,
          &cx_,
          &cy_,
          &cphi_,
          &ex_,
          &ey_,
          &ephi_,
          &dx_,
          &dy_,
          &dphi_,
          &hx_,
          &hy_,
          &hphi_};
}

std::vector<const std::vector<double>*> Integrator::StateArrays() const {
  const auto arrays = const_cast<Integrator*>(this)->StateArrays();
  return {arrays.begin(), arrays.end()};
}

namespace {

// The four loops below are element by element (no sum across disks), so any vector width gives
// every disk the same IEEE operations in the same order: GCC builds them for AVX-512, AVX2 and
// the baseline and picks one per CPU at load time (target_clones), bit-identical to each other
// (-ffp-contract=off on dem/: no FMA). Gear-5's 18 arrays made its predictor and corrector ~17 %
// of a step at N = 4000 (bench/README.md, "Ninth session").
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RATCHET_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define RATCHET_VECTOR_CLONES
#endif

// Gear predictor on one DOF array: Taylor series to fifth order (unscaled derivatives).
RATCHET_VECTOR_CLONES
void GearPredict(double dt,
                 std::size_t n,
                 double* __restrict q,
                 double* __restrict v,
                 double* __restrict a,
                 double* __restrict b,
                 double* __restrict c,
                 const double* __restrict e,
                 double* __restrict disp) {
  const double h2 = dt / 2, h3 = dt / 3, h4 = dt / 4, h5 = dt / 5;
  for (std::size_t k = 0; k < n; ++k) {
    const double dq = dt * (v[k] + h2 * (a[k] + h3 * (b[k] + h4 * (c[k] + h5 * e[k]))));
    q[k] += dq;
    disp[k] = dq;
    v[k] += dt * (a[k] + h2 * (b[k] + h3 * (c[k] + h4 * e[k])));
    a[k] += dt * (b[k] + h2 * (c[k] + h3 * e[k]));
    b[k] += dt * (c[k] + h2 * e[k]);
    c[k] += dt * e[k];
  }
}

// Gear corrector: r_k += c_k (dt^2/2) da with r_k = dt^k x^(k) / k!.
RATCHET_VECTOR_CLONES
void GearCorrect(const double* cc,
                 double dt,
                 std::size_t n,
                 const double* __restrict force,
                 const double* __restrict inv_m,
                 double* __restrict q,
                 double* __restrict v,
                 double* __restrict a,
                 double* __restrict b,
                 double* __restrict c,
                 double* __restrict e) {
  const double k0 = cc[0] * dt * dt / 2, k1 = cc[1] * dt / 2, k3 = cc[3] * 3.0 / dt,
               k4 = cc[4] * 12.0 / (dt * dt), k5 = cc[5] * 60.0 / (dt * dt * dt);
  for (std::size_t k = 0; k < n; ++k) {
    const double a_new = force[k] * inv_m[k];
    const double da = a_new - a[k];
    q[k] += k0 * da;
    v[k] += k1 * da;
    a[k] = a_new;
    b[k] += k3 * da;
    c[k] += k4 * da;
    e[k] += k5 * da;
  }
}

RATCHET_VECTOR_CLONES
void VerletPredict(double dt,
                   std::size_t n,
                   double* __restrict q,
                   double* __restrict v,
                   const double* __restrict a,
                   double* __restrict h) {
  const double half = 0.5 * dt;
  for (std::size_t k = 0; k < n; ++k) {
    const double vh = v[k] + half * a[k];
    h[k] = vh;
    q[k] += dt * vh;
    v[k] = vh + half * a[k];  // velocity estimate at t + dt for velocity-dependent forces
  }
}

RATCHET_VECTOR_CLONES
void VerletCorrect(double dt,
                   std::size_t n,
                   const double* __restrict force,
                   const double* __restrict inv_m,
                   double* __restrict v,
                   double* __restrict a,
                   const double* __restrict h) {
  const double half = 0.5 * dt;
  for (std::size_t k = 0; k < n; ++k) {
    const double a_new = force[k] * inv_m[k];
    a[k] = a_new;
    v[k] = h[k] + half * a_new;
  }
}

double WallAcceleration(const Wall& w) {
  return (w.applied_force - w.particle_force - w.damping * w.v) / w.mass;
}

}  // namespace

void Integrator::Predict(double dt, Particles* p, std::vector<Wall>* walls) {
  PredictDisks(dt, p, 0, p->size());
  PredictWalls(dt, walls);
}

void Integrator::Correct(double dt, Particles* p, std::vector<Wall>* walls) {
  CorrectDisks(dt, p, 0, p->size());
  CorrectWalls(dt, walls);
}

void Integrator::PredictDisks(double dt, Particles* p, std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  if (type_ == IntegratorType::kGear5) {
    GearPredict(dt, n, p->x.data() + b, p->vx.data() + b, ax_.data() + b, bx_.data() + b, cx_.data() + b, ex_.data() + b, dx_.data() + b);
    GearPredict(dt, n, p->y.data() + b, p->vy.data() + b, ay_.data() + b, by_.data() + b, cy_.data() + b, ey_.data() + b, dy_.data() + b);
    GearPredict(dt,
                n,
                p->angle.data() + b,
                p->omega.data() + b,
                aphi_.data() + b,
                bphi_.data() + b,
                cphi_.data() + b,
                ephi_.data() + b,
                dphi_.data() + b);
  } else {
    VerletPredict(dt, n, p->x.data() + b, p->vx.data() + b, ax_.data() + b, hx_.data() + b);
    VerletPredict(dt, n, p->y.data() + b, p->vy.data() + b, ay_.data() + b, hy_.data() + b);
    VerletPredict(dt, n, p->angle.data() + b, p->omega.data() + b, aphi_.data() + b, hphi_.data() + b);
  }
}

void Integrator::PredictWalls(double dt, std::vector<Wall>* walls) {
  for (Wall& w : *walls) {
    switch (w.motion) {
      case WallMotion::kFixed:
        w.step_displacement = 0.0;
        break;
      case WallMotion::kPrescribed:
        w.step_displacement = w.v * dt;
        w.s += w.step_displacement;
        break;
      case WallMotion::kMobile:
        if (type_ == IntegratorType::kGear5) {
          GearPredict(dt,
                      1,
                      &w.s,
                      &w.v,
                      &w.deriv[0],
                      &w.deriv[1],
                      &w.deriv[2],
                      &w.deriv[3],
                      &w.step_displacement);
        } else {
          VerletPredict(dt, 1, &w.s, &w.v, &w.deriv[0], &w.v_half);
          w.step_displacement = w.v_half * dt;
        }
        break;
    }
  }
}

void Integrator::CorrectDisks(double dt, Particles* p, std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  if (type_ == IntegratorType::kGear5) {
    GearCorrect(c_,
                dt,
                n,
                p->fx.data() + b,
                p->inv_mass.data() + b,
                p->x.data() + b,
                p->vx.data() + b,
                ax_.data() + b,
                bx_.data() + b,
                cx_.data() + b,
                ex_.data() + b);
    GearCorrect(c_,
                dt,
                n,
                p->fy.data() + b,
                p->inv_mass.data() + b,
                p->y.data() + b,
                p->vy.data() + b,
                ay_.data() + b,
                by_.data() + b,
                cy_.data() + b,
                ey_.data() + b);
    GearCorrect(c_,
                dt,
                n,
                p->torque.data() + b,
                p->inv_inertia.data() + b,
                p->angle.data() + b,
                p->omega.data() + b,
                aphi_.data() + b,
                bphi_.data() + b,
                cphi_.data() + b,
                ephi_.data() + b);
  } else {
    VerletCorrect(dt, n, p->fx.data() + b, p->inv_mass.data() + b, p->vx.data() + b, ax_.data() + b, hx_.data() + b);
    VerletCorrect(dt, n, p->fy.data() + b, p->inv_mass.data() + b, p->vy.data() + b, ay_.data() + b, hy_.data() + b);
    VerletCorrect(
        dt, n, p->torque.data() + b, p->inv_inertia.data() + b, p->omega.data() + b, aphi_.data() + b, hphi_.data() + b);
  }
}

void Integrator::CorrectWalls(double dt, std::vector<Wall>* walls) {
  for (Wall& w : *walls) {
    if (w.motion != WallMotion::kMobile) continue;
    // Force per unit mass, so that the generic correctors can be reused with inv_m = 1.
    const double f = WallAcceleration(w);
    const double one = 1.0;
    if (type_ == IntegratorType::kGear5) {
      GearCorrect(
          c_, dt, 1, &f, &one, &w.s, &w.v, &w.deriv[0], &w.deriv[1], &w.deriv[2], &w.deriv[3]);
    } else {
      VerletCorrect(dt, 1, &f, &one, &w.v, &w.deriv[0], &w.v_half);
    }
  }
}

void Integrator::InitialAccelerations(const Particles& p, std::vector<Wall>* walls) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    ax_[k] = p.fx[k] * p.inv_mass[k];
    ay_[k] = p.fy[k] * p.inv_mass[k];
    aphi_[k] = p.torque[k] * p.inv_inertia[k];
  }
  for (Wall& w : *walls) {
    if (w.motion == WallMotion::kMobile) w.deriv[0] = WallAcceleration(w);
  }
}

void Integrator::SwitchTo(IntegratorType type, std::size_t n, std::vector<Wall>* walls) {
  if (type == type_) return;
  // ax_, ay_, aphi_ hold x'' at the current state in both schemes: Gear's corrected
  // acceleration (c_2 = 1: the force of the last evaluation over the mass) and Verlet's a_new.
  type_ = type;
  if (type_ == IntegratorType::kGear5) {
    for (auto* v : {&bx_, &by_, &bphi_, &cx_, &cy_, &cphi_, &ex_, &ey_, &ephi_, &dx_, &dy_, &dphi_})
      v->assign(n, 0.0);
    for (auto* v : {&hx_, &hy_, &hphi_}) v->clear();
  } else {
    for (auto* v : {&hx_, &hy_, &hphi_}) v->assign(n, 0.0);
    for (auto* v : {&bx_, &by_, &bphi_, &cx_, &cy_, &cphi_, &ex_, &ey_, &ephi_, &dx_, &dy_, &dphi_})
      v->clear();
  }
  for (Wall& w : *walls) {
    w.deriv[1] = w.deriv[2] = w.deriv[3] = 0.0;  // Gear's third to fifth derivatives; s'' kept
    w.v_half = 0.0;
  }
}

}  // namespace dem
