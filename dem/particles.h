#pragma once
// The particles of a DEM scene, stored as a structure of arrays: one contiguous array per
// attribute, indexed by the particle's current slot. Slots change when the store is sorted
// spatially or when escaped particles are dropped; `id` is the particle's permanent number, kept
// for output and for matching runs. Everything that refers to particles by slot (bonds, the
// neighbour list, contact histories) is remapped through the permutation that reorder() applies.
#include "dem/vector.h"

#include <cstdint>
#include <vector>

namespace floe::dem
{
  class StateArchive;

  /// How a particle moves: by Newton's laws, with a prescribed velocity (a clamped pusher row),
  /// with its velocity along x prescribed and the rest (heave, sway, spin) by Newton's laws
  /// (a floating pusher row: it drives the drift without holding the sheet's bending), or by
  /// Newton's laws behind a plate: its centre may not fall behind its plate's face
  /// (ParticleStore::plate_x), which moves along +x with the drift, and it is free ahead of it (a
  /// pusher plate's row: it pushes the sheet and never pulls it, so it does not hold the sheet's
  /// back square).
  enum class Motion : std::int8_t
  {
    free       = 0,
    prescribed = 1,
    pushed     = 2,
    plate      = 3,
  };

  /// Marks a slot that no longer exists in a remapping (a dropped particle).
  constexpr std::uint32_t invalid_slot = 0xffffffffu;

  class ParticleStore
  {
  public:
    /// Appends a sphere at rest, of radius [m] and density [kg/m^3] of material @p material.
    /// Returns its slot.
    std::size_t add(const Vec3 &position, double radius, double density, std::uint8_t material,
                    const Vec3 &velocity = Vec3::Zero());

    /// Appends copies of @p other's particles (position, velocity, spin, radius, mass, material,
    /// motion; no force yet, no broken bonds), each with a new permanent id of this store.
    void append(const ParticleStore &other);

    /// Drives particle @p i by @p motion; behind a plate (Motion::plate), the plate's face is at
    /// the particle's centre now.
    void drive(std::size_t i, Motion motion);

    /// The permanent id the next particle added will get.
    std::uint32_t next_id() const { return next_id_; }

    std::size_t size() const { return position.size(); }
    bool        empty() const { return position.empty(); }

    /// Reorders every attribute so that new slot k holds old slot new_to_old[k]. Slots missing
    /// from @p new_to_old are dropped.
    void reorder(const std::vector<std::uint32_t> &new_to_old);

    /// Heap bytes held by the arrays.
    std::size_t memory_bytes() const;

    /// Writes every array to, or reads it from, a checkpoint (dem/checkpoint.h).
    void archive_state(StateArchive &archive);

    std::vector<Vec3> position;         ///< x [m]
    std::vector<Vec3> velocity;         ///< v [m/s]
    std::vector<Vec3> angular_velocity; ///< w [rad/s]
    std::vector<Vec3> force;            ///< summed force of this step [N]
    std::vector<Vec3> torque;           ///< summed torque of this step [N m]

    std::vector<double> radius;          ///< R [m]
    std::vector<double> mass;            ///< m [kg]
    std::vector<double> inverse_mass;    ///< 1/m [1/kg]
    std::vector<double> inverse_inertia; ///< 1/I = 1 / (2/5 m R^2) [1/(kg m^2)]

    std::vector<std::uint8_t>  material;       ///< index into the MaterialTable
    std::vector<Motion>        motion;         ///< free, prescribed, pushed or behind a plate
    /// For a particle behind a plate (Motion::plate), the x [m] its centre may not go behind: the
    /// plate's face, moving with the drift; set where the particle is by put_behind_plate().
    std::vector<double>        plate_x;
    std::vector<std::uint32_t> id;             ///< permanent particle number
    std::vector<std::uint16_t> n_broken_bonds; ///< bonds of this particle that broke

  private:
    std::uint32_t next_id_ = 0;
  };
} // namespace floe::dem
