#include "coupling/coupling_stability.h"

#include "dem/input_error.h"
#include "dem/material.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace floe::coupling
{
  namespace
  {
    /// Appends printf's text of @p format and @p args (each piece under 512 characters) to @p line.
    template <typename... Args>
    void
    append(std::string &line, const char *format, const Args... args)
    {
      char piece[512];
      std::snprintf(piece, sizeof piece, format, args...);
      line += piece;
    }

    /// The ice the sheet's edge presses on the surface, as the spheres it is made of: the surface
    /// vertices it meets are gathered into footprints a sphere's diameter apart, each footprint
    /// one sphere's load (a uniform pressure over its vertices' areas) and its ice's mass, so
    /// that no load pattern finer than a sphere (which no ice can press) enters the ratio.
    struct ContactPatch
    {
      std::vector<double> ice_mass; ///< of each footprint [kg]
      /// each footprint's vertices, their share of its load (by area, summing to one), and the
      /// surface's outward normal at each
      std::vector<std::vector<std::size_t>>     vertex;
      std::vector<std::vector<double>>          share;
      std::vector<std::vector<Eigen::Vector3d>> normal;
      std::size_t                               n_vertices = 0;
    };

    /// The vertices within a sphere's @p diameter of the sheet's height range that face the ice
    /// (the sheet's centroid in front of them), a third of their triangles' area each, in ice
    /// of @p areal_mass [kg/m^2], gathered into footprints: each vertex to the nearest of
    /// centres taken greedily at least a diameter apart.
    ContactPatch
    contact_patch(const dem::ParticleStore &particles, const dem::TriangleMeshWall &wall, const double areal_mass,
                  const double diameter)
    {
      const std::vector<dem::Vec3> &x = wall.vertices();
      std::vector<Eigen::Vector3d>  normal(x.size(), Eigen::Vector3d::Zero());
      std::vector<double>           area(x.size(), 0.0);
      for (const auto &t : wall.triangles())
        {
          const Eigen::Vector3d n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]); // twice the area
          for (const std::uint32_t v : t)
            normal[v] += n, area[v] += n.norm() / 6.0;
        }
      const Eigen::Vector3d horizontal(1.0, 1.0, 0.0);
      const dem::Vec3 axis = std::accumulate(x.begin(), x.end(), dem::Vec3(dem::Vec3::Zero())) / x.size();
      dem::Vec3       ice  = dem::Vec3::Zero();
      double          low = HUGE_VAL, high = -HUGE_VAL;
      for (const dem::Vec3 &p : particles.position)
        ice += p, low = std::min(low, p.z()), high = std::max(high, p.z());
      ice /= particles.size();
      std::vector<std::size_t> met;
      for (std::size_t v = 0; v < x.size(); ++v)
        {
          if (normal[v].squaredNorm() == 0.0 || x[v].z() < low - diameter || x[v].z() > high + diameter)
            continue;
          normal[v].normalize();
          if (normal[v].dot((x[v] - axis).cwiseProduct(horizontal)) < 0.0)
            normal[v] = -normal[v]; // outward
          if (normal[v].dot((ice - x[v]).cwiseProduct(horizontal)) > 0.0)
            met.push_back(v);
        }
      std::vector<std::size_t> centre;
      for (const std::size_t v : met)
        if (std::none_of(centre.begin(), centre.end(), [&](const std::size_t c) { return (x[c] - x[v]).norm() < diameter; }))
          centre.push_back(v);
      ContactPatch patch;
      patch.n_vertices = met.size();
      patch.ice_mass.assign(centre.size(), 0.0);
      patch.vertex.resize(centre.size()), patch.share.resize(centre.size()), patch.normal.resize(centre.size());
      for (const std::size_t v : met)
        {
          std::size_t nearest = 0;
          for (std::size_t c = 1; c < centre.size(); ++c)
            if ((x[centre[c]] - x[v]).squaredNorm() < (x[centre[nearest]] - x[v]).squaredNorm())
              nearest = c;
          patch.ice_mass[nearest] += areal_mass * area[v];
          patch.vertex[nearest].push_back(v), patch.share[nearest].push_back(areal_mass * area[v]);
          patch.normal[nearest].push_back(normal[v]);
        }
      for (std::size_t c = 0; c < centre.size(); ++c)
        for (double &share : patch.share[c])
          share /= patch.ice_mass[c];
      return patch;
    }

    /// The largest ratio of the ice's mass in contact to the structure's apparent mass over one
    /// window, by power iteration on G x = sqrt(m_i) a(sqrt(m_i) x): the normal loads sqrt(m_i) x
    /// pressed on the patch and the mean normal acceleration a they give the structure over its
    /// first window from rest, v / window (both models hold the load over the window; Newmark's
    /// answer is (M + window^2 K / 4)^-1 f, the mass and the stiffness the load meets).
    double
    largest_ice_to_structure_mass(structure::Structure &structure, const ContactPatch &patch)
    {
      constexpr int    max_iterations = 100;
      constexpr double tolerance      = 1e-4;
      const std::vector<double> rest = structure.state();
      const std::size_t         n    = patch.ice_mass.size();
      std::vector<Eigen::Vector3d> load(structure.surface_vertices().size(), Eigen::Vector3d::Zero());
      std::vector<Eigen::Vector3d> u, v;
      Eigen::VectorXd              x = Eigen::VectorXd::Ones(n), y(n);
      double                       ratio = 0.0;
      for (int iteration = 0; iteration < max_iterations; ++iteration)
        {
          x.normalize();
          for (std::size_t c = 0; c < n; ++c)
            for (std::size_t k = 0; k < patch.vertex[c].size(); ++k)
              load[patch.vertex[c][k]] = -std::sqrt(patch.ice_mass[c]) * x[c] * patch.share[c][k] * patch.normal[c][k];
          structure.restore(rest);
          structure.advance(load);
          structure.surface_motion(u, v);
          for (std::size_t c = 0; c < n; ++c)
            {
              double normal_velocity = 0.0;
              for (std::size_t k = 0; k < patch.vertex[c].size(); ++k)
                normal_velocity -= patch.share[c][k] * patch.normal[c][k].dot(v[patch.vertex[c][k]]);
              y[c] = std::sqrt(patch.ice_mass[c]) * normal_velocity / structure.time_step();
            }
          const double previous = ratio;
          ratio                 = x.dot(y);
          x                     = y;
          if (std::abs(ratio - previous) <= tolerance * std::abs(ratio) || x.norm() == 0.0)
            break;
        }
      structure.restore(rest);
      return std::abs(ratio); // negative: the structure turns against the load within a window
    }
  } // namespace

  double
  staggered_contact_growth(const double mass_ratio, const double damping_ratio, const double contact_time,
                           const double time_step, const unsigned int steps_per_exchange)
  {
    if (!(mass_ratio < HUGE_VAL) || !(contact_time < HUGE_VAL))
      return 0.0;
    // In the sphere's units (m = 1): k from t_c = pi sqrt(m / k); the structure a free mass mu.
    const double k = std::pow(M_PI / contact_time, 2), c = 2.0 * damping_ratio * std::sqrt(k);
    const double dt = time_step, window = steps_per_exchange * dt;
    // The sphere's x, v, a; the surface's x, v at the window's ends.
    using State = Eigen::Matrix<double, 7, 1>;
    Eigen::Matrix<double, 7, 7> map;
    for (int j = 0; j < 7; ++j)
      {
        State s = State::Unit(j);
        double x = s[0], v = s[1], a = s[2], load = 0.0;
        for (unsigned int i = 0; i < steps_per_exchange; ++i)
          {
            const double along = (i + 1.0) / steps_per_exchange;
            const double wall_x = s[3] + along * (s[5] - s[3]), wall_v = s[4] + along * (s[6] - s[4]);
            x += dt * v + 0.5 * dt * dt * a;
            const double half = v + 0.5 * dt * a, force = -k * (x - wall_x) - c * (half - wall_v);
            v = half + 0.5 * dt * force, a = force;
            load -= force / steps_per_exchange;
          }
        // The structure holds the window's mean load over the next window.
        const double next_v = s[6] + window * load / mass_ratio;
        const double next_x = s[5] + window * s[6] + 0.5 * window * window * load / mass_ratio;
        map.col(j) << x, v, a, s[5], s[6], next_x, next_v;
      }
    const double radius = map.eigenvalues().cwiseAbs().maxCoeff();
    return std::max(0.0, std::pow(radius, contact_time / window) - 1.0);
  }

  double
  CouplingStability::fastest_frequency() const
  {
    return highest_frequency > 0.0 ? highest_frequency : contact_time < HUGE_VAL ? 0.5 / contact_time : 0.0;
  }

  bool
  CouplingStability::within_bound(const bool implicit) const
  {
    return (implicit || growth_per_contact <= max_growth_per_contact) &&
           window <= max_window_per_contact * contact_time &&
           2.0 * M_PI * highest_frequency * window <= max_mode_turn_per_window;
  }

  std::string
  CouplingStability::describe(const unsigned int steps_per_exchange, const bool implicit,
                              const unsigned int substeps) const
  {
    std::string line;
    const char *unit = substeps > 1 ? "substep" : "window"; // what the assessment's window is
    if (substeps > 1)
      append(line, "coupling: structural substep %.3g s (%u DEM steps, %u to the window of %u)", window,
             steps_per_exchange / substeps, substeps, steps_per_exchange);
    else
      append(line, "coupling: exchange window %.3g s (%u DEM steps)", window, steps_per_exchange);
    append(line, ", %.3g of the ice's contact time %.3g s (at most %.3g; contact damping ratio %.2f)",
           window / contact_time, contact_time, max_window_per_contact, damping_ratio);
    const double turn = 2.0 * M_PI * fastest_frequency() * window;
    if (highest_frequency > 0.0)
      append(line,
                              "; the highest mode kept (%.4g Hz) turns %.3g rad per %s (at most %.3g)", highest_frequency,
                              turn, unit, max_mode_turn_per_window);
    else if (contact_time < HUGE_VAL)
      append(line,
                              "; the contacts excite the elastic model up to 1 / (2 t_c) = %.4g Hz, which turns %.3g rad per "
                              "%s", fastest_frequency(), turn, unit);
    if (!implicit && turn > accurate_turn_per_window) // the lag's error, which iterating removes
      append(line,
                              " (beyond %.3g rad the interface's work is off by about a quarter of the turn: expect %.0f %%)",
                              accurate_turn_per_window, 100.0 * turn / 4.0);
    if (contact_vertices == 0)
      append(line, "; the sheet's edge meets none of the surface");
    else
      {
        append(line,
                                "; the structure's apparent mass over a %s is %.3g times the ice's in contact (%.3g "
                                "kg/m^2 on %zu surface vertices in %zu sphere-sized footprints); the staggered contact "
                                "grows %.3g %% per contact time (at most %.3g %%, ",
                                unit, mass_ratio, ice_areal_mass, contact_vertices,
                                footprints, 100.0 * growth_per_contact,
                                100.0 * max_growth_per_contact);
        if (longest_window_steps == 0)
          append(line, "which no window keeps at this apparent mass)");
        else if (longest_window_steps >= max_steps_tried)
          append(line,
                                  "which every window up to %u steps keeps at this apparent mass)", max_steps_tried);
        else
          append(line,
                                  "which windows up to %u steps keep at this apparent mass)", longest_window_steps);
      }
    append(line, "%s",
                  within_bound(implicit)     ? ""
                  : implicit ? ": BEYOND the implicit exchange's bound (its structural step's or its mode's part)"
                             : ": BEYOND the explicit exchange's stability bound");
    return line;
  }

  void
  CouplingStability::check(const unsigned int steps_per_exchange, const bool implicit,
                           const unsigned int substeps) const
  {
    if (within_bound(implicit))
      return;
    const std::string what = substeps > 1 ? "Coupling/steps per exchange = " + std::to_string(steps_per_exchange) +
                                              " in Coupling/structure substeps = " + std::to_string(substeps) + " (" +
                                              std::to_string(steps_per_exchange / substeps) + " DEM steps a substep)"
                                          : "Coupling/steps per exchange = " + std::to_string(steps_per_exchange);
    std::string message = what + " is beyond the " +
                          (implicit ? "implicit exchange's bound (the explicit one's without the added mass, which "
                                      "the iterations cure): "
                                    : "explicit exchange's stability bound: ") +
                          describe(steps_per_exchange, implicit, substeps) + ". ";
    if (!implicit && growth_per_contact > max_growth_per_contact && longest_window_steps == 0)
      message += "The ice in contact outweighs what the structure moves with over a window, at any window (the "
                 "added-mass instability of a partitioned scheme): no window cures it; make the structure "
                 "heavier or stiffer at the waterline (Structure/density, Structure/wall thickness, Structure/youngs "
                 "modulus, Structure/top mass)";
    else
      {
        const auto steps = [&](const double seconds) {
          return static_cast<unsigned int>(std::min<double>(max_steps_tried, seconds / time_step));
        };
        unsigned int most = std::min(implicit ? max_steps_tried : longest_window_steps,
                                     steps(max_window_per_contact * contact_time));
        if (highest_frequency > 0.0)
          most = std::min(most, steps(max_mode_turn_per_window / (2.0 * M_PI * highest_frequency)));
        const std::string why = implicit ? " (the structure takes each structural step's mean load: over a longer "
                                           "one the ice's contacts begin and end within it, and the answer is wrong "
                                           "however well the window converges)"
                                         : " (the structure's apparent mass is smaller over a shorter window, and is "
                                           "assessed again when the scene runs with it)";
        std::string advice = "Exchange more often: at most " + std::to_string(most) + " steps per exchange";
        if (implicit && most > 0)
          {
            unsigned int k = 1; // the fewest substeps of the window within the bound
            while (steps_per_exchange % k != 0 || steps_per_exchange / k > most)
              ++k;
            advice = "Step the structure more often: at most " + std::to_string(most) +
                     " DEM steps per structural step (Coupling/structure substeps = " + std::to_string(k) + ", " +
                     std::to_string(steps_per_exchange / k) + " DEM steps each, keeps the window)";
          }
        message += most > 0 ? advice + why + ", or take a shorter DEM step (Run/time step)"
                            : std::string("No window is within the bound");
        if (!implicit && growth_per_contact > max_growth_per_contact)
          message += ", or exchange implicitly (Coupling/exchange = implicit)";
        if (modes_kept > 1)
          message += ", or keep fewer modes (Structure/modes)";
      }
    message += " (Coupling/refuse beyond stability bound = false runs it anyway, under the run's energy checks)";
    throw dem::InputError(message);
  }

  CouplingStability
  assess_coupling_stability(const dem::System &system, const dem::TriangleMeshWall &wall, structure::Structure &structure)
  {
    CouplingStability         s;
    const dem::ParticleStore &particles = system.particles();
    s.window        = structure.time_step();
    s.time_step     = system.time_step();
    s.contact_time  = system.time_step_limits().contact;
    s.damping_ratio = std::abs(dem::restitution_damping_beta(wall.interaction().restitution));
    if (structure.mode() == structure::StructureMode::modal)
      {
        const std::vector<double> f = structure.natural_frequencies(); // the kept modes first
        const std::size_t kept = std::min(f.size(), structure.cost().dofs);
        s.modes_kept           = kept;
        s.highest_frequency    = kept ? *std::max_element(f.begin(), f.begin() + kept) : 0.0;
      }
    if (particles.size() == 0)
      return s;
    double mass = 0.0, radius = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      mass += particles.mass[i], radius += particles.radius[i];
    mass /= particles.size(), radius /= particles.size();
    s.ice_areal_mass         = mass / (2.0 * std::sqrt(3.0) * radius * radius);
    const ContactPatch patch = contact_patch(particles, wall, s.ice_areal_mass, 2.0 * radius);
    s.contact_vertices       = patch.n_vertices;
    s.footprints             = patch.ice_mass.size();
    if (patch.ice_mass.empty())
      return s;
    const double ice_to_structure = largest_ice_to_structure_mass(structure, patch);
    s.mass_ratio                  = ice_to_structure > 0.0 ? 1.0 / ice_to_structure : HUGE_VAL;
    const auto growth = [&](const unsigned int n) {
      return staggered_contact_growth(s.mass_ratio, s.damping_ratio, s.contact_time, s.time_step, n);
    };
    const unsigned int n  = static_cast<unsigned int>(std::lround(s.window / s.time_step));
    s.growth_per_contact  = growth(n);
    s.longest_window_steps = CouplingStability::max_steps_tried;
    for (unsigned int m = 1; m <= CouplingStability::max_steps_tried; ++m)
      if (growth(m) > CouplingStability::max_growth_per_contact)
        {
          s.longest_window_steps = m - 1;
          break;
        }
    return s;
  }
} // namespace floe::coupling
