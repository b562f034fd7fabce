#pragma once
// A wall whose surface is a closed-form shape (physics.md section 5, with the contact law of
// section 2): a plane, a cylinder. Everything such a wall does apart from its geometry is here
// once: the checks of what every wall has (velocity, material, interaction), the coefficients of
// the particle materials against it, the candidate list with its tangential histories (a shape
// touches a particle at most once), the rebuild check, the force loop, the translation and the
// checkpoint. It is not a mesh (see TriangleMeshWall) and it does not rotate.
//
// A Shape is a small struct that supplies only what differs between shapes:
//   static constexpr const char *name;      the kind, for messages ("plane")
//   struct Parameters;                      its geometric parameters, with defaults
//   Shape(const Parameters &, const std::string &prefix)   checks them (InputError named with
//                                           prefix) and prepares the geometry (unit vectors)
//   WallContactGeometry geometry(const Vec3 &centre) const
//   static constexpr Vec3 Shape::*reference_point   the point that translates with the wall
//
// Call order: prepare() once; update_candidates() at every neighbour-list rebuild (and whenever
// needs_update() says so); add_forces() then move() every step.
#include "dem/checkpoint.h"
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/vector.h"
#include "dem/wall/wall_contact.h"

#include <cstdint>
#include <string>
#include <vector>

namespace floe::dem
{
  /// The parameters of a wall of @p Shape, in SI units: the shape's own, and what every wall has.
  template <class Shape>
  struct AnalyticWallParameters : Shape::Parameters
  {
    std::string           name = Shape::name;
    Material              material{"steel", 2.0e11, 0.3, 7850.0}; ///< the wall's solid
    InteractionProperties interaction;             ///< with the particles: e, mu, mu_r
    Vec3                  velocity = Vec3::Zero(); ///< translation velocity [m/s]
  };

  /// A rigid wall of the closed-form shape @p Shape, moving with a constant velocity: the
  /// contact of each particle that touches it, the load on it, its state for a checkpoint (see
  /// the comment at the top of this file for what a Shape supplies).
  template <class Shape>
  class AnalyticWall
  {
  public:
    using Parameters = AnalyticWallParameters<Shape>;

    /// Throws InputError naming the parameter when a value is out of range (the shape's, a
    /// non-finite velocity, a bad material or interaction).
    explicit AnalyticWall(const Parameters &parameters);

    // The protocol of every wall (wall.h), for a shape that a particle touches at most once.
    void                prepare(const MaterialTable &materials); ///< the law's pair coefficients
    const ContactTable &coefficients() const { return coefficients_; } ///< per particle material
    /// The candidates: the particles whose surface lies within @p skin [m] of the shape, each
    /// keeping its tangential history through @p old_to_new (empty: the slots did not change).
    void update_candidates(const ParticleStore &particles, double skin, const std::vector<std::uint32_t> &old_to_new);
    /// Moved more than @p skin / 2 [m] since update_candidates(), or never updated.
    bool needs_update(double skin) const;
    /// Each touching candidate's load on the particle; the total on the wall (about 0). @p dt [s].
    void add_forces(ParticleStore &particles, double dt);
    void move(double dt); ///< translates the shape by velocity * @p dt [s]

    Vec3 total_force() const { return candidates_.total_force_on_wall(); }   ///< on the wall [N]
    Vec3 total_moment() const { return candidates_.total_moment_on_wall(); } ///< about 0 [N m]
    const std::string &name() const { return parameters_.name; }

    /// The shape where it is now: its geometry(centre) gives the signed distance [m] of a
    /// particle centre [m] from the surface and the unit normal towards its nearest point.
    const Shape &shape() const { return shape_; }
    std::size_t  n_candidates() const { return candidates_.size(); }

    /// Writes the position, the candidates and their histories to, or reads them from, a
    /// checkpoint (dem/checkpoint.h).
    void archive_state(StateArchive &archive);

  private:
    /// "plane wall 'floor': ", the start of the wall's error messages.
    static std::string
    message_prefix(const Parameters &parameters)
    {
      return std::string(Shape::name) + " wall '" + parameters.name + "': ";
    }

    const Vec3 &reference_point() const { return shape_.*Shape::reference_point; }

    Parameters              parameters_;
    Shape                   shape_;
    Vec3                    reference_at_update_;
    bool                    updated_ = false;
    ContactTable            coefficients_;
    SingleContactCandidates candidates_;
  };

  // The members are defined out of the class, so that they are not inline: each shape's header
  // declares its wall an extern template and its .cc file compiles it once.

  template <class Shape>
  AnalyticWall<Shape>::AnalyticWall(const Parameters &parameters)
    : parameters_(parameters)
    , shape_(parameters, message_prefix(parameters))
    , reference_at_update_(reference_point())
  {
    require_finite(message_prefix(parameters) + "velocity", parameters.velocity, "m/s");
    parameters.material.check();
    parameters.interaction.check(parameters.name);
  }

  template <class Shape>
  void
  AnalyticWall<Shape>::prepare(const MaterialTable &materials)
  {
    coefficients_ = materials.with_wall(parameters_.material, parameters_.interaction);
  }

  template <class Shape>
  void
  AnalyticWall<Shape>::update_candidates(const ParticleStore              &particles,
                                         const double                      skin,
                                         const std::vector<std::uint32_t> &old_to_new)
  {
    candidates_.rebuild(particles, skin, old_to_new,
                        [this](const Vec3 &centre) { return shape_.geometry(centre); });
    reference_at_update_ = reference_point();
    updated_             = true;
  }

  template <class Shape>
  bool
  AnalyticWall<Shape>::needs_update(const double skin) const
  {
    return !updated_ || (reference_point() - reference_at_update_).norm() > 0.5 * skin;
  }

  template <class Shape>
  void
  AnalyticWall<Shape>::add_forces(ParticleStore &particles, const double dt)
  {
    std::visit(
      [&](const auto &table) {
        candidates_.add_forces(particles, table, parameters_.velocity, dt,
                               [this](const Vec3 &centre) { return shape_.geometry(centre); });
      },
      coefficients_);
  }

  template <class Shape>
  void
  AnalyticWall<Shape>::move(const double dt)
  {
    shape_.*Shape::reference_point += parameters_.velocity * dt;
  }

  template <class Shape>
  void
  AnalyticWall<Shape>::archive_state(StateArchive &archive)
  {
    archive(shape_.*Shape::reference_point);
    archive(reference_at_update_);
    archive(updated_);
    candidates_.archive_state(archive);
  }
} // namespace floe::dem
