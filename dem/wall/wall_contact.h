#pragma once
// What every wall of the DEM shares (physics.md sections 2 and 5). A wall is rigid and infinitely
// massive, so a particle–wall contact is the scene's contact law (contact/contact_law.h) with
// R* = R_i and m* = m_i. Like LIGGGHTS, we treat a wall as flat at the contact whatever its
// curvature (a cylinder of radius Rc would give 1/R* = 1/R_i + 1/Rc across its axis for a strict
// Hertz contact; we do not mix it in). This file gives the load of one such contact and the
// candidate list of the walls that touch a particle at most once (a plane, a cylinder). It is
// not a wall itself: the triangle-mesh wall keeps its own, per-feature contact lists.
#include "dem/checkpoint.h"
#include "dem/contact/contact_law.h"
#include "dem/input_error.h"
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/vector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace floe::dem
{
  /// What one particle–wall contact exerts on the particle.
  struct WallContactLoad
  {
    Vec3 force;               ///< on the particle [N]; the wall gets -force
    Vec3 torque;              ///< on the particle, about its centre [N m]
    Vec3 moment_about_origin; ///< on the particle, about the origin [N m]; the wall gets minus it
  };

  /// The load of @p law with coefficients @p c in a contact between particle @p i and a wall
  /// (physics.md section 2, R* = R_i, m* = m_i). The contact point is the wall's nearest point,
  /// at R_i - overlap from the centre along @p normal; the relative velocity there includes the particle's spin. The wall
  /// does not rotate, so the rolling resistance opposes the particle's own angular velocity.
  /// @param normal         unit vector from the particle centre towards the wall's nearest point
  /// @param overlap        R_i minus the distance from the centre to the wall [m], > 0
  /// @param wall_velocity  velocity of the wall at the contact point [m/s]
  /// @param dt             time step [s]
  /// @param tangential_displacement  delta_t of this contact [m], updated
  template <class Law>
  inline WallContactLoad
  wall_contact_load(const Law                        &law,
                    const typename Law::Coefficients &c,
                    const ParticleStore              &particles,
                    const std::size_t                 i,
                    const Vec3                       &normal,
                    const double                      overlap,
                    const Vec3                       &wall_velocity,
                    const double                      dt,
                    Vec3                             &tangential_displacement)
  {
    const double radius = particles.radius[i];
    const Vec3   lever  = (radius - overlap) * normal; // centre -> contact point
    const Vec3   spin   = particles.angular_velocity[i];
    const Vec3   relative_velocity = particles.velocity[i] + spin.cross(lever) - wall_velocity;
    const ContactForce contact = law(c, overlap, radius, particles.mass[i], normal,
                                     relative_velocity, dt, tangential_displacement);
    const Vec3 torque = lever.cross(contact.force) +
                        rolling_resistance_torque(c, radius, contact.normal_force_magnitude, spin);
    return {contact.force, torque, particles.position[i].cross(contact.force) + torque};
  }

  /// Throws InputError unless every component of @p value is finite.
  inline void
  require_finite(const std::string &parameter, const Vec3 &value, const std::string &unit)
  {
    static const char *const component[] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d)
      require_in_range(parameter + " " + component[d], value[d], unit, -HUGE_VAL, Bound::open,
                       HUGE_VAL, Bound::open);
  }

  /// Below this many candidates [-] a wall's force loop runs on one thread: starting the threads
  /// would cost more than the contacts.
  constexpr std::size_t min_candidates_per_parallel_loop = 256;

  /// Where a wall that a particle touches at most once lies, seen from a particle centre.
  struct WallContactGeometry
  {
    Vec3   normal;   ///< unit vector from the centre towards the wall's nearest point
    double distance; ///< signed distance from the centre to the wall surface [m], < 0 inside
  };

  /// Candidate particles of a wall that touches each particle at most once (a plane, a
  /// cylinder), with each candidate's tangential history and its load of the last step. The wall
  /// passes its geometry as a callable `WallContactGeometry geometry(const Vec3 &centre)`.
  /// Call order: rebuild() at every neighbour-list rebuild, add_forces() every step.
  class SingleContactCandidates
  {
  public:
    /// Particles whose surface lies within @p skin [m] of the wall become the candidates. The
    /// history of a candidate that stays one is carried through @p old_to_new (old slot -> new
    /// slot or invalid_slot; an empty vector means the slots did not change).
    template <typename WallGeometry>
    void
    rebuild(const ParticleStore              &particles,
            const double                      skin,
            const std::vector<std::uint32_t> &old_to_new,
            const WallGeometry               &geometry)
    {
      const std::vector<std::pair<std::uint32_t, Vec3>> carried = carried_histories(old_to_new);
      slots_.clear();
      for (std::uint32_t i = 0; i < particles.size(); ++i)
        if (geometry(particles.position[i]).distance - particles.radius[i] < skin)
          slots_.push_back(i);
      tangential_displacement_.assign(slots_.size(), Vec3::Zero());
      auto next = carried.begin();
      for (std::size_t k = 0; k < slots_.size(); ++k)
        {
          while (next != carried.end() && next->first < slots_[k])
            ++next;
          if (next != carried.end() && next->first == slots_[k])
            tangential_displacement_[k] = next->second;
        }
      force_.assign(slots_.size(), Vec3::Zero());
      moment_.assign(slots_.size(), Vec3::Zero());
    }

    /// Adds the contact load of every touching candidate to particles.force and .torque, and
    /// sums the load on the wall (serially, so that the totals do not depend on the threads).
    /// @param coefficients   the law and its coefficients per particle material (entry (m, 0))
    /// @param wall_velocity  the wall's translation velocity [m/s]
    /// @param dt             time step [s]
    template <class Law, typename WallGeometry>
    void
    add_forces(ParticleStore        &particles,
               const LawTable<Law>  &coefficients,
               const Vec3           &wall_velocity,
               const double          dt,
               const WallGeometry   &geometry)
    {
#pragma omp parallel for schedule(static) \
  if (slots_.size() >= min_candidates_per_parallel_loop)
      for (std::size_t k = 0; k < slots_.size(); ++k)
        add_force(k, particles, coefficients, wall_velocity, dt,
                  geometry(particles.position[slots_[k]]));
      total_force_on_wall_  = Vec3::Zero();
      total_moment_on_wall_ = Vec3::Zero();
      for (std::size_t k = 0; k < slots_.size(); ++k)
        {
          total_force_on_wall_ -= force_[k];
          total_moment_on_wall_ -= moment_[k];
        }
    }

    /// Writes the candidates, their histories and loads to, or reads them from, a checkpoint.
    void
    archive_state(StateArchive &archive)
    {
      archive(slots_);
      archive(tangential_displacement_);
      archive(force_);
      archive(moment_);
      archive(total_force_on_wall_);
      archive(total_moment_on_wall_);
    }

    std::size_t size() const { return slots_.size(); }
    const Vec3 &total_force_on_wall() const { return total_force_on_wall_; }   ///< [N]
    const Vec3 &total_moment_on_wall() const { return total_moment_on_wall_; } ///< [N m]

  private:
    /// The non-zero histories of the present candidates, keyed by their new slot, sorted.
    std::vector<std::pair<std::uint32_t, Vec3>>
    carried_histories(const std::vector<std::uint32_t> &old_to_new) const
    {
      std::vector<std::pair<std::uint32_t, Vec3>> carried;
      for (std::size_t k = 0; k < slots_.size(); ++k)
        {
          if (tangential_displacement_[k].squaredNorm() == 0.0)
            continue;
          const std::uint32_t slot = old_to_new.empty() ? slots_[k] : old_to_new.at(slots_[k]);
          if (slot != invalid_slot)
            carried.emplace_back(slot, tangential_displacement_[k]);
        }
      std::sort(carried.begin(), carried.end(),
                [](const auto &a, const auto &b) { return a.first < b.first; });
      return carried;
    }

    template <class Law>
    void
    add_force(const std::size_t          k,
              ParticleStore             &particles,
              const LawTable<Law>       &coefficients,
              const Vec3                &wall_velocity,
              const double               dt,
              const WallContactGeometry &geometry)
    {
      const std::uint32_t i = slots_[k];
      assert(i < particles.size() && particles.material[i] < coefficients.entries.size());
      const double overlap = particles.radius[i] - geometry.distance;
      if (overlap <= 0.0)
        {
          tangential_displacement_[k] = Vec3::Zero(); // the contact ended: its history goes
          force_[k]  = Vec3::Zero();
          moment_[k] = Vec3::Zero();
          return;
        }
      const WallContactLoad load =
        wall_contact_load(coefficients.law, coefficients(particles.material[i], 0), particles, i,
                          geometry.normal, overlap, wall_velocity, dt,
                          tangential_displacement_[k]);
      particles.force[i] += load.force;
      particles.torque[i] += load.torque;
      force_[k]  = load.force;
      moment_[k] = load.moment_about_origin;
    }

    std::vector<std::uint32_t> slots_;                   ///< candidate particles, ascending
    std::vector<Vec3>          tangential_displacement_; ///< delta_t per candidate [m]
    std::vector<Vec3>          force_;                   ///< on the particle, last step [N]
    std::vector<Vec3>          moment_;                  ///< on the particle about 0 [N m]
    Vec3 total_force_on_wall_  = Vec3::Zero();
    Vec3 total_moment_on_wall_ = Vec3::Zero();
  };
} // namespace floe::dem
