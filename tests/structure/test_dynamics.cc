// Structural dynamics: the first bending frequencies of a clamped tube against the closed form,
// converging as the mesh is refined; exact energy conservation of undamped average-acceleration
// Newmark (and HHT-alpha dissipating); the Rayleigh damping ratio recovered from a free decay;
// the modal model matching the full model under a low-frequency load.
#include "structure/elastic_model.h"
#include "structure/modal.h"
#include "structure/newmark.h"
#include "structure/structure_model.h"
#include "structure/parameter_error.h"
#include "tube.h"

#include <deal.II/base/function.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

using namespace floe::structure;
using namespace dealii;

namespace
{
  /// A clamped tube's mesh, mapping and FE model.
  struct ClampedTube
  {
    ClampedTube(const test_shapes::Tube &tube, unsigned int around, unsigned int along) : mapping(2)
    {
      make_shell_mesh(tube.shell(around, along), triangulation);
      Supports supports;
      supports.clamped = boundary::foundation;
      model = std::make_unique<ElasticModel>(triangulation, mapping, 2, tube.material, supports);
    }
    Triangulation<3>              triangulation;
    MappingQ<3>                   mapping;
    std::unique_ptr<ElasticModel> model;
  };

  double
  total_energy(const NewmarkIntegrator &integrator)
  {
    return integrator.kinetic_energy() + integrator.strain_energy();
  }
} // namespace

TEST(Modes, ClampedTubeBendingFrequencyConvergesToTheClosedForm)
{
  const test_shapes::Tube tube;
  const double closed_form = tube.first_frequency();
  std::vector<double> f1;
  for (const unsigned int along : {4u, 8u, 16u})
    {
      ClampedTube clamped(tube, 16, along);
      const Modes modes = compute_modes(*clamped.model, 2);
      const std::vector<double> f = modes.frequencies_hz();
      EXPECT_NEAR(f[0], f[1], 1e-4 * f[0]); // bending in x and in y
      f1.push_back(f[0]);
      std::printf("cells along %2u: f1 = %.4f Hz (Euler-Bernoulli %.4f Hz, %+.2f %%)\n", along, f[0],
                  closed_form, 100.0 * (f[0] / closed_form - 1.0));
    }
  EXPECT_LT(std::abs(f1[2] - f1[1]), 0.5 * std::abs(f1[1] - f1[0]));
  // Shear and rotary inertia lower a tube of length / radius 20 by about 1 % below Euler–Bernoulli.
  EXPECT_NEAR(f1[2], closed_form, 0.02 * closed_form);
  EXPECT_LT(f1[2], closed_form);
}

TEST(Newmark, UndampedAverageAccelerationKeepsTheEnergy)
{
  const test_shapes::Tube tube;
  ClampedTube clamped(tube, 12, 8);
  const Modes modes = compute_modes(*clamped.model, 2);
  const double period = 2.0 * M_PI / modes.omega[0];
  // Start from a mix of the first modes and a bit of every other one (a random-ish field).
  FeVector u = clamped.model->make_vector(), v = clamped.model->make_vector();
  u.add(1e-3, modes.shapes[0]);
  v.add(0.5, modes.shapes[1]);
  for (unsigned int i = 0; i < u.size(); ++i)
    u(i) += 1e-7 * std::sin(0.37 * i);
  clamped.model->constraints().set_zero(u);

  NewmarkIntegrator newmark(*clamped.model, period / 40, 0.0, 0.0, 0.0);
  newmark.set_state(u, v, clamped.model->make_vector());
  const double energy = total_energy(newmark);
  const FeVector zero = clamped.model->make_vector();
  double worst = 0.0;
  for (int step = 0; step < 200; ++step)
    {
      newmark.advance(zero);
      worst = std::max(worst, std::abs(total_energy(newmark) / energy - 1.0));
    }
  EXPECT_LT(worst, 1e-9);

  NewmarkIntegrator hht(*clamped.model, period / 40, 0.1, 0.0, 0.0);
  hht.set_state(u, v, zero);
  for (int step = 0; step < 200; ++step)
    hht.advance(zero);
  EXPECT_LT(total_energy(hht), 0.999 * energy); // the high frequencies are damped out
}

// A load held over each step and changed at every one (the exchange's window-mean loads): the
// undamped average acceleration's energy grows by exactly the loads' work f_n+1 . (u_n+1 - u_n),
// the DEM side's work on a surface moving linearly across the window; HHT's step, which carries
// the acceleration and makes it jump with the load, tends to the same motion as alpha -> 0.
TEST(Newmark, ALoadHeldOverEachStepDoesTheWorkOfItsStepAndHHTTendsToIt)
{
  const test_shapes::Tube tube;
  ClampedTube clamped(tube, 12, 8);
  const Modes  modes  = compute_modes(*clamped.model, 1);
  const double period = 2.0 * M_PI / modes.omega[0], dt = period / 40;
  FeVector     f = clamped.model->make_vector(), du = clamped.model->make_vector();
  NewmarkIntegrator              newmark(*clamped.model, dt, 0.0, 0.0, 0.0);
  std::vector<NewmarkIntegrator> hht;
  for (const double alpha : {1e-5, 1e-6})
    hht.emplace_back(*clamped.model, dt, alpha, 0.0, 0.0);
  double work = 0.0;
  for (int step = 0; step < 120; ++step)
    {
      // A load on every DoF that swings and changes size, one value per step.
      for (unsigned int i = 0; i < f.size(); ++i)
        f(i) = 1e-2 * std::sin(0.37 * i + 0.9 * step) * (1.0 + (step % 7));
      clamped.model->constraints().set_zero(f);
      du = newmark.displacement();
      newmark.advance(f);
      for (NewmarkIntegrator &h : hht)
        h.advance(f);
      du.sadd(-1.0, 1.0, newmark.displacement());
      work += f * du;
    }
  EXPECT_NEAR(newmark.external_work(), work, 1e-12 * std::abs(work));
  EXPECT_NEAR(total_energy(newmark), work, 1e-9 * std::abs(work));
  // HHT's motion and energy differ from the average acceleration's in proportion to alpha.
  std::vector<double> apart, lost;
  for (const NewmarkIntegrator &h : hht)
    {
      FeVector difference = h.displacement();
      difference -= newmark.displacement();
      apart.push_back(difference.l2_norm() / newmark.displacement().l2_norm());
      lost.push_back(1.0 - total_energy(h) / work);
      std::printf("HHT: motion apart %.3g, energy short of the work by %.3g\n", apart.back(), lost.back());
    }
  EXPECT_LT(apart[0], 1e-3);
  EXPECT_NEAR(apart[0] / apart[1], 10.0, 2.0);
  EXPECT_GT(lost[1], 0.0);
  EXPECT_NEAR(lost[0] / lost[1], 10.0, 2.0);
}

// The integrator's fused product over the upper triangle is the two matrices' own products:
// M x + K y to round-off (a row's entries times 1e-16 of the largest term).
TEST(Newmark, TheFusedMassAndStiffnessProductIsTheSumOfTheTwoProducts)
{
  const test_shapes::Tube tube;
  ClampedTube clamped(tube, 12, 8);
  const ElasticModel &model = *clamped.model;
  FeVector x = model.make_vector(), y = model.make_vector();
  for (unsigned int i = 0; i < x.size(); ++i)
    x(i) = std::cos(0.71 * i), y(i) = 1e-3 * std::sin(1.3 * i);
  FeVector fused = model.make_vector(), reference = model.make_vector(), ky = model.make_vector();
  MassStiffnessProduct(model.mass_matrix(), model.stiffness_matrix()).vmult(fused, x, y);
  model.mass_matrix().vmult(reference, x);
  model.stiffness_matrix().vmult(ky, y);
  reference += ky;
  const double scale = reference.linfty_norm();
  fused -= reference;
  EXPECT_LT(fused.linfty_norm(), 1e-12 * scale);
  EXPECT_GT(ky.linfty_norm(), 0.1 * scale); // both products matter in the sum
}

TEST(Newmark, FreeDecayRecoversTheRayleighDampingRatio)
{
  const test_shapes::Tube tube;
  ClampedTube clamped(tube, 12, 8);
  const Modes modes = compute_modes(*clamped.model, 1);
  const double f1 = modes.frequencies_hz()[0], zeta = 0.05;
  const RayleighDamping damping{zeta, zeta, f1, 3.0 * f1};
  const auto [a, b] = damping.coefficients(f1, 3.0 * f1);

  NewmarkIntegrator newmark(*clamped.model, 1.0 / (f1 * 200.0), 0.0, a, b);
  FeVector u = clamped.model->make_vector(), m_phi = clamped.model->make_vector();
  u.add(1e-3, modes.shapes[0]);
  newmark.set_state(u, clamped.model->make_vector(), clamped.model->make_vector());
  clamped.model->mass_matrix().vmult(m_phi, modes.shapes[0]);

  // Peaks of the modal coordinate q = phi^T M u over five periods.
  std::vector<double> peaks;
  double previous = 1e-3, current = 1e-3;
  const FeVector zero = clamped.model->make_vector();
  for (int step = 0; step < 1000; ++step)
    {
      newmark.advance(zero);
      const double next = m_phi * newmark.displacement();
      if (current > previous && current > next)
        peaks.push_back(current);
      previous = current, current = next;
    }
  ASSERT_GE(peaks.size(), 3u);
  const double decrement = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1);
  const double measured  = decrement / std::sqrt(4.0 * M_PI * M_PI + decrement * decrement);
  std::printf("damping ratio: input %.4f, from the free decay %.4f\n", zeta, measured);
  EXPECT_NEAR(measured, zeta, 0.03 * zeta);
}

TEST(ModalModel, MatchesTheFullModelUnderALowFrequencyLoadAndConvergesWithTheModes)
{
  StructureParameters p; // the study's cone in steel, clamped at the foundation
  p.damping.ratio_1 = p.damping.ratio_2 = 0.0;
  p.n_modes = 2;
  p.mode    = StructureMode::elastic;
  const double dt = 5e-5;
  auto full = Structure::make(p);
  full->set_time_step(dt);
  const double f1 = full->natural_frequencies()[0];
  std::vector<std::unique_ptr<Structure>> modal;
  const std::vector<unsigned int> kept{2, 6, 12};
  for (const unsigned int n : kept)
    {
      p.mode    = StructureMode::modal;
      p.n_modes = n;
      modal.push_back(Structure::make(p));
      modal.back()->set_time_step(dt);
      ASSERT_NEAR(modal.back()->natural_frequencies()[0], f1, 1e-9 * f1);
    }

  // A load on the ice side of the waterline ring, rising smoothly at a tenth of f1.
  const auto &x = full->surface_vertices();
  std::vector<std::size_t> loaded;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k].z()) < 1e-9 && x[k].x() < 0.0)
      loaded.push_back(k);
  const double period = 10.0 / f1;
  const int n_steps = static_cast<int>(period / dt);
  std::vector<Eigen::Vector3d> loads(x.size(), Eigen::Vector3d::Zero()), d_full, d_modal, v;
  // The loaded vertices' mean displacement along the load: the displacement conjugate to the load,
  // which every added mode increases (quasi-statically).
  const auto mean_x = [&](const std::vector<Eigen::Vector3d> &d) {
    double sum = 0.0;
    for (const std::size_t k : loaded)
      sum += d[k].x() / loaded.size();
    return sum;
  };
  // The truncation shows in the quasi-static peak (the full model's own time error, a phase,
  // dominates the instantaneous difference): compare the largest displacements.
  std::vector<double> peak(kept.size(), 0.0);
  double largest = 0.0;
  for (int step = 1; step <= n_steps; ++step)
    {
      const double force = 500.0 * 0.5 * (1.0 - std::cos(2.0 * M_PI * step * dt / period));
      for (const std::size_t k : loaded)
        loads[k] = Eigen::Vector3d(force / loaded.size(), 0.0, 0.0);
      full->advance(loads);
      full->surface_motion(d_full, v);
      largest = std::max(largest, mean_x(d_full));
      for (std::size_t m = 0; m < kept.size(); ++m)
        {
          modal[m]->advance(loads);
          modal[m]->surface_motion(d_modal, v);
          peak[m] = std::max(peak[m], mean_x(d_modal));
        }
    }
  std::vector<double> error;
  for (std::size_t m = 0; m < kept.size(); ++m)
    {
      error.push_back(std::abs(peak[m] / largest - 1.0));
      std::printf("peak waterline displacement (loaded half ring): full model %.5g m; modal model with %2u modes "
                  "%.5g m (%+.2f %%)\n", largest, kept[m], peak[m], 100.0 * (peak[m] / largest - 1.0));
    }
  EXPECT_LT(error[1], error[0]);
  EXPECT_LT(error[2], error[1]);
  EXPECT_LT(error[2], 0.05);
  // Undamped: the loads' work is the structure's energy, in both models.
  for (const Structure *s : {full.get(), modal.back().get()})
    {
      const StructureEnergy e = s->energy();
      EXPECT_NEAR(e.kinetic + e.strain, e.external_work, 1e-6 * e.external_work);
    }
}

TEST(Supports, SpringsAtTheFoundationTendToTheClampAsTheyStiffen)
{
  StructureParameters p;
  p.mode    = StructureMode::elastic;
  p.n_modes = 2;
  const double clamped = Structure::make(p)->natural_frequencies()[0];
  double previous = 0.0;
  for (const double stiffness : {1e11, 1e13, 1e15})
    {
      p.foundation_stiffness = stiffness;
      const double f = Structure::make(p)->natural_frequencies()[0];
      std::printf("foundation springs %.0e Pa/m: f1 = %.2f Hz (clamped %.2f Hz)\n", stiffness, f, clamped);
      EXPECT_GT(f, previous);
      EXPECT_LT(f, clamped * (1.0 + 1e-6));
      previous = f;
    }
  EXPECT_NEAR(previous, clamped, 0.01 * clamped);
}

TEST(Supports, TopMassIsCarriedByTheMassMatrix)
{
  // A free cone: u^T M u for a unit rigid translation is its whole mass, the top mass included.
  StructureParameters p;
  Triangulation<3> triangulation;
  make_shell_mesh(cone_shell(p), triangulation);
  const MappingQ<3> mapping(2);
  Supports supports;
  supports.mass_boundary = boundary::top;
  supports.lumped_mass   = 50.0;
  const ElasticModel with_mass(triangulation, mapping, 2, p.material, supports);
  const ElasticModel without(triangulation, mapping, 2, p.material, Supports{});
  for (const ElasticModel *model : {&with_mass, &without})
    {
      FeVector translation = model->make_vector();
      VectorTools::interpolate(mapping, model->dof_handler(),
                               Functions::ConstantFunction<3>(std::vector<double>{0.0, 1.0, 0.0}), translation);
      EXPECT_NEAR(quadratic_form(model->mass_matrix(), translation), model->total_mass(), 1e-9 * model->total_mass());
    }
  EXPECT_NEAR(with_mass.total_mass() - without.total_mass(), 50.0, 1e-9);
}

TEST(Modes, ClampedSolidRodBendsAtTheClosedFormFrequency)
{
  // A solid steel rod, radius 0.05 m, 2 m long: f_1 with I = pi r^4 / 4, A = pi r^2.
  ShellDescription rod;
  rod.outer_profile = {Point<2>(0.05, 0.0), Point<2>(0.05, 2.0)};
  rod.cells_along   = {16};
  rod.thickness     = 0.0;
  rod.cells_around  = 8;
  rod.cells_through = 1;
  rod.solid         = true;
  Triangulation<3> triangulation;
  make_shell_mesh(rod, triangulation);
  const MappingQ<3> mapping(2);
  Supports supports;
  supports.clamped = boundary::foundation;
  const ElasticMaterial steel{2.0e11, 0.3, 7850.0};
  const ElasticModel model(triangulation, mapping, 2, steel, supports);
  const double f = compute_modes(model, 2).frequencies_hz()[0];
  const double r = 0.05, closed_form = 1.8751 * 1.8751 / (2.0 * M_PI) *
                                       std::sqrt(steel.youngs_modulus * (M_PI * std::pow(r, 4) / 4.0) /
                                                 (steel.density * M_PI * r * r * std::pow(2.0, 4)));
  std::printf("solid rod: f1 = %.4f Hz, Euler-Bernoulli %.4f Hz (%+.2f %%)\n", f, closed_form, 100.0 * (f / closed_form - 1.0));
  EXPECT_NEAR(f, closed_form, 0.01 * closed_form);
}

TEST(ModalModel, TakesTheScenesDampingRatioPerModeAndElasticRefusesThem)
{
  // Rayleigh's zeta(omega) = a / (2 omega) + b omega / 2 by default; a ratio per mode, the last
  // repeated, where the scene gives them.
  StructureParameters p;
  p.mode    = StructureMode::modal;
  p.n_modes = 3;
  const std::unique_ptr<Structure> rayleigh = Structure::make(p);
  const std::vector<double> f = rayleigh->natural_frequencies(), zeta_rayleigh = rayleigh->damping_ratios();
  ASSERT_EQ(zeta_rayleigh.size(), 3u);
  EXPECT_NEAR(zeta_rayleigh[0], p.damping.ratio_1, 1e-9); // fitted at the first frequency
  p.modal_damping_ratios = {0.01, 0.03};
  EXPECT_EQ(Structure::make(p)->damping_ratios(), (std::vector<double>{0.01, 0.03, 0.03}));
  p.mode = StructureMode::elastic;
  EXPECT_THROW(p.check(), ParameterError);
  p.mode                 = StructureMode::modal;
  p.modal_damping_ratios = {1.0};
  EXPECT_THROW(p.check(), ParameterError);
}

TEST(ModalIntegrator, ASawToothLoadGivesTheSteadyStateAmplitudeOfItsFourierSeries)
{
  // One mode, q'' + 2 zeta w q' + w^2 q = F(t), under the saw-tooth F = F0 (t mod T) / T of an ice
  // load that builds and breaks. Its steady state is the Fourier series
  //   q = F0 / (2 w^2) + sum_k c_k e^(i k W t) / (w^2 - k^2 W^2 + 2 i zeta w k W),  c_k = i F0 / (2 pi k),
  // whose peak-to-peak the integrator must reach below, at and above resonance (W / w = 0.5, 1, 2).
  const double w = 2.0 * M_PI * 1.0, zeta = 0.02, f0 = 10.0;
  for (const double ratio : {0.5, 1.0, 2.0})
    {
      const double W = ratio * w, period = 2.0 * M_PI / W;
      const auto series = [&](const double t) {
        std::complex<double> q = f0 / (2.0 * w * w);
        for (int k = -4000; k <= 4000; ++k)
          if (k != 0)
            q += std::complex<double>(0.0, f0 / (2.0 * M_PI * k)) * std::exp(std::complex<double>(0.0, k * W * t)) /
                 std::complex<double>(w * w - k * k * W * W, 2.0 * zeta * w * k * W);
        return q.real();
      };
      const unsigned int steps_per_period = 4000;
      const double       dt               = period / steps_per_period;
      ModalIntegrator    oscillator({w}, {zeta}, dt);
      // 12 decay times 1 / (zeta w) bring the start's transient below 1e-5 of the response.
      const unsigned int periods = static_cast<unsigned int>(std::ceil(12.0 / (zeta * w) / period));
      double lowest = HUGE_VAL, highest = -HUGE_VAL, series_lowest = HUGE_VAL, series_highest = -HUGE_VAL;
      for (unsigned int n = 0; n < periods * steps_per_period; ++n)
        {
          const double phase = std::fmod((n + 0.5) * dt, period); // the load at the step's middle
          oscillator.advance({f0 * phase / period});
          if (n >= (periods - 1) * steps_per_period)
            {
              lowest = std::min(lowest, oscillator.coordinates()[0]);
              highest = std::max(highest, oscillator.coordinates()[0]);
            }
        }
      for (unsigned int j = 0; j < 400; ++j)
        {
          const double q = series((j + 0.5) * period / 400.0);
          series_lowest = std::min(series_lowest, q), series_highest = std::max(series_highest, q);
        }
      const double amplitude = highest - lowest, expected = series_highest - series_lowest;
      std::printf("W / w = %.1f: peak-to-peak %.6f, Fourier series %.6f (%+.3f %%)\n", ratio, amplitude, expected,
                  100.0 * (amplitude / expected - 1.0));
      EXPECT_NEAR(amplitude, expected, 1e-3 * expected);
    }
}
