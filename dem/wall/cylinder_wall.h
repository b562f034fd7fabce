#pragma once
// A finite solid cylinder whose lateral surface particles touch from outside: the pins and
// supports of a bending test (cases.md section 1). The surface is closed-form: radius Rc about
// the axis segment of half-length h round `axis_point`. A particle beside the segment touches the
// lateral surface at the foot of its centre, with overlap R - (rho - Rc) (rho: distance from the
// axis); a particle beyond an end touches the rim circle there. The end caps are not part of the
// wall, so make the cylinder longer than what it supports. Following LIGGGHTS, the contact treats
// the wall as flat (R* = R_i, see wall_contact.h), not as a convex surface of radius Rc. The
// cylinder may translate with a constant velocity; it does not spin.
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
  /// The parameters of a cylinder wall, in SI units.
  struct CylinderWallParameters
  {
    std::string           name        = "cylinder";
    Vec3                  axis_point  = Vec3::Zero();  ///< centre of the axis segment at time 0 [m]
    Vec3                  axis        = Vec3::UnitY(); ///< axis direction, any non-zero length [-]
    double                radius      = 0.05;          ///< Rc [m], > 0
    double                half_length = 0.5;           ///< h [m], > 0
    Material              material{"steel", 2.0e11, 0.3, 7850.0}; ///< the wall's solid
    InteractionProperties interaction;                 ///< with the particles: e, mu, mu_r
    Vec3                  velocity = Vec3::Zero();     ///< translation velocity [m/s]
  };

  class CylinderWall
  {
  public:
    /// Throws InputError naming the parameter when a value is out of range (zero axis,
    /// non-positive radius or half-length, non-finite point or velocity, bad material).
    explicit CylinderWall(const CylinderWallParameters &parameters);

    /// Coefficients of each particle material against this wall; once, before add_forces().
    void prepare(const MaterialTable &materials);
    /// The coefficients of each particle material against this wall, from prepare().
    const std::vector<HertzMindlinCoefficients> &coefficients() const { return coefficients_; }

    /// Candidates: the particles whose surface is within @p skin [m] of the lateral surface.
    /// Keeps the tangential history of those that remain, mapped through @p old_to_new (old slot
    /// -> new slot or invalid_slot; empty when the slots did not change).
    void update_candidates(const ParticleStore              &particles,
                           double                            skin,
                           const std::vector<std::uint32_t> &old_to_new);

    /// True when the cylinder moved more than @p skin / 2 [m] since update_candidates(), or
    /// when that was never called.
    bool needs_update(double skin) const;

    /// Adds the Hertz–Mindlin load of every touching candidate to particles.force and .torque;
    /// records the total force and moment (about the origin) on the wall. @p dt [s].
    void add_forces(ParticleStore &particles, double dt);

    /// Translates the cylinder by velocity * @p dt [s].
    void move(double dt);

    Vec3               total_force() const;  ///< on the wall, last add_forces() [N]
    Vec3               total_moment() const; ///< on the wall, about the origin [N m]
    const std::string &name() const { return parameters_.name; }

    /// Signed distance [m] of @p centre [m] from the lateral surface (or its rim beyond an end),
    /// and the unit normal towards the nearest point. A centre on the axis is pushed out along a
    /// fixed direction normal to the axis.
    WallContactGeometry geometry(const Vec3 &centre) const;

    const Vec3 &axis_point() const { return axis_point_; } ///< centre of the axis now [m]
    std::size_t n_candidates() const { return candidates_.size(); }

    /// Writes the position, the candidates and their histories to, or reads them from, a
    /// checkpoint (dem/checkpoint.h).
    void archive_state(StateArchive &archive);

  private:
    CylinderWallParameters                parameters_;
    Vec3                                  axis_;          ///< unit
    Vec3                                  perpendicular_; ///< a unit vector normal to the axis
    Vec3                                  axis_point_;
    Vec3                                  axis_point_at_update_;
    bool                                  updated_ = false;
    std::vector<HertzMindlinCoefficients> coefficients_;
    SingleContactCandidates               candidates_;
  };
} // namespace floe::dem
