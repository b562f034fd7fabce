#pragma once
// An infinite plane wall (physics.md section 5, with the contact law of section 2): the solid
// half-space behind a plane through `point` with the unit normal pointing to the particles. It
// serves as the floor or side of a box, a pusher plate, or a flat test surface. A particle
// touches it once, at the foot of its centre on the plane, with overlap R - (x - p).n; a centre
// that got behind the plane is pushed out, never through. The plane may translate with a constant
// velocity; it does not rotate. It is not a finite plate: use a TriangleMeshWall for that.
//
// Call order: prepare() once; update_candidates() at every neighbour-list rebuild (and whenever
// needs_update() says so); add_forces() then move() every step.
#include "dem/material.h"
#include "dem/particles.h"
#include "dem/vector.h"
#include "dem/wall/wall_contact.h"

#include <cstdint>
#include <string>
#include <vector>

namespace floe::dem
{
  /// The parameters of a plane wall, in SI units.
  struct PlaneWallParameters
  {
    std::string           name   = "plane";
    Vec3                  point  = Vec3::Zero();  ///< a point of the plane at time 0 [m]
    Vec3                  normal = Vec3::UnitZ(); ///< towards the particles, any length > 0 [-]
    Material              material{"steel", 2.0e11, 0.3, 7850.0}; ///< the wall's solid
    InteractionProperties interaction;            ///< with the particles: e, mu, mu_r
    Vec3                  velocity = Vec3::Zero();///< translation velocity [m/s]
  };

  class PlaneWall
  {
  public:
    /// Throws InputError naming the parameter when a value is out of range (zero normal,
    /// non-finite point or velocity, bad material or interaction).
    explicit PlaneWall(const PlaneWallParameters &parameters);

    /// Coefficients of each particle material against this wall; once, before add_forces().
    void prepare(const MaterialTable &materials);
    /// The coefficients of each particle material against this wall, from prepare().
    const std::vector<HertzMindlinCoefficients> &coefficients() const { return coefficients_; }

    /// Candidates: the particles whose surface is within @p skin [m] of the plane. Keeps the
    /// tangential history of those that remain, mapped through @p old_to_new (old slot -> new
    /// slot or invalid_slot; empty when the slots did not change).
    void update_candidates(const ParticleStore              &particles,
                           double                            skin,
                           const std::vector<std::uint32_t> &old_to_new);

    /// True when the plane moved more than @p skin / 2 [m] since update_candidates(), or when
    /// that was never called.
    bool needs_update(double skin) const;

    /// Adds the Hertz–Mindlin load of every touching candidate to particles.force and .torque;
    /// records the total force and moment (about the origin) on the wall. @p dt [s].
    void add_forces(ParticleStore &particles, double dt);

    /// Translates the plane by velocity * @p dt [s].
    void move(double dt);

    Vec3               total_force() const;  ///< on the wall, last add_forces() [N]
    Vec3               total_moment() const; ///< on the wall, about the origin [N m]
    const std::string &name() const { return parameters_.name; }

    /// Signed distance [m] of @p centre [m] from the plane, and the unit normal towards it.
    WallContactGeometry geometry(const Vec3 &centre) const;

    const Vec3 &point() const { return point_; }   ///< a point of the plane now [m]
    const Vec3 &normal() const { return normal_; } ///< unit, towards the particles
    std::size_t n_candidates() const { return candidates_.size(); }

    /// Writes the position, the candidates and their histories to, or reads them from, a
    /// checkpoint (dem/checkpoint.h).
    void archive_state(StateArchive &archive);

  private:
    PlaneWallParameters                   parameters_;
    Vec3                                  normal_;
    Vec3                                  point_;
    Vec3                                  point_at_update_;
    bool                                  updated_ = false;
    std::vector<HertzMindlinCoefficients> coefficients_;
    SingleContactCandidates               candidates_;
  };
} // namespace floe::dem
