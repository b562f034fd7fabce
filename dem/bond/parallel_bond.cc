#include "dem/bond/parallel_bond.h"

#include "dem/checkpoint.h"
#include "dem/contact/particle_contact.h"
#include "dem/input_error.h"
#include "dem/permute.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace floe::dem
{
  namespace
  {
    /// Bonds per block of ParallelBondModel::apply().
    constexpr std::size_t block_size = 64;

    /// The geometry of one block of bonds, bond k of the block at index k: the square roots and
    /// divisions of a whole block in one loop that the compiler vectorises, ahead of the bond law,
    /// which then does not wait on them bond after bond.
    struct BondGeometry
    {
      std::array<Vec3, block_size>   separation;       ///< x_j - x_i [m]
      std::array<double, block_size> distance;         ///< |x_j - x_i| [m]
      std::array<double, block_size> inverse_distance; ///< [1/m]

      void
      compute(const BondStore &bonds, const std::size_t begin, const std::size_t n,
              const ParticleStore &p)
      {
        // The squared norms as Vec3::norm() sums them, so that the distances are its bits.
        for (std::size_t k = 0; k < n; ++k)
          {
            separation[k] = p.position[bonds.second[begin + k]] - p.position[bonds.first[begin + k]];
            distance[k]   = separation[k].squaredNorm();
          }
#pragma omp simd
        for (std::size_t k = 0; k < n; ++k)
          {
            distance[k]         = std::sqrt(distance[k]);
            inverse_distance[k] = 1.0 / distance[k];
          }
      }
    };
  } // namespace

  inline bool
  ParallelBondModel::apply_one(BondStore &bonds, const std::size_t b, ParticleStore &p,
                               const MaterialTable &materials, const double dt, const double time,
                               const Vec3 &separation, const double distance,
                               const double inverse_distance, BrokenBond &broken) const
  {
    const std::uint32_t i = bonds.first[b];
    const std::uint32_t j = bonds.second[b];
    if (distance < p.radius[i] + p.radius[j])
      add_particle_contact(p, i, j, separation, distance, materials.pair(p.material[i], p.material[j]),
                           dt, bonds.contact_history[b]);
    else
      bonds.contact_history[b].setZero();
    if (bonds.state[b] != BondState::intact)
      return false;

    const Vec3   normal = separation * inverse_distance;
    const double gap    = distance - p.radius[i] - p.radius[j];
    // The bond's centre, the same point seen from either particle (swap-symmetric).
    const Vec3 arm_i = (p.radius[i] + 0.5 * gap) * normal;
    const Vec3 arm_j = arm_i - separation;
    const Vec3 motion_of_j = (p.velocity[j] + p.angular_velocity[j].cross(arm_j) -
                              p.velocity[i] - p.angular_velocity[i].cross(arm_i)) * dt;
    const Vec3 rotation_of_j = (p.angular_velocity[j] - p.angular_velocity[i]) * dt;

    // kb_n A and kb_s A are stored; kb_n I = kb_n A Rb^2 / 4 and kb_s J = kb_s A Rb^2 / 2
    // (A = pi Rb^2, I = pi Rb^4 / 4, J = pi Rb^4 / 2; physics.md section 3).
    const double rb_squared = bonds.radius[b] * bonds.radius[b];
    const double axial      = bonds.axial_stiffness[b];
    const double shear_k    = bonds.shear_stiffness[b];

    const double normal_force = axial * (distance - bonds.length[b]); // tension > 0
    Vec3 &shear   = bonds.shear_force_on_second[b];
    Vec3 &bending = bonds.bending_moment_on_second[b];
    double &twist = bonds.twisting_moment[b];
    const double twist_angle = rotation_of_j.dot(normal);
    shear   = rotate_into_plane(shear, normal) - shear_k * tangential_part(motion_of_j, normal);
    bending = rotate_into_plane(bending, normal) -
              (0.25 * axial * rb_squared) * (rotation_of_j - twist_angle * normal);
    twist -= (0.5 * shear_k * rb_squared) * twist_angle;

    const Vec3 force_on_j  = shear - normal_force * normal;
    const Vec3 moment_on_j = twist * normal + bending;
    p.force[j] += force_on_j;
    p.force[i] -= force_on_j;
    p.torque[j] += arm_j.cross(shear) + moment_on_j;
    p.torque[i] -= arm_i.cross(shear) + moment_on_j;

    // Failure (physics.md 3): sigma = F_n/A + |M_b| Rb/I >= sigma_max, tau = |F_s|/A + |M_t| Rb/J
    // >= tau_max; multiplied by A, with A Rb / I = 4 / Rb and A Rb / J = 2 / Rb.
    const double area       = pi * rb_squared;
    const double inverse_rb = 1.0 / bonds.radius[b];
    const double tensile    = normal_force + 4.0 * inverse_rb * bending.norm();
    const double shearing   = shear.norm() + 2.0 * inverse_rb * std::abs(twist);
    const double tensile_capacity = parameters_.tensile_strength * area;
    const double shear_capacity   = parameters_.shear_strength * area;
    if (tensile < tensile_capacity && shearing < shear_capacity)
      return false;
    // The mode whose ratio (>= 1 breaks) is larger.
    bonds.state[b] = tensile * shear_capacity >= shearing * tensile_capacity ? BondState::broken_tension
                                                                             : BondState::broken_shear;
    broken = {p.id[i], p.id[j], time, p.position[i] + arm_i, bonds.state[b]};
    ++p.n_broken_bonds[i];
    ++p.n_broken_bonds[j];
    return true;
  }

  void
  ParallelBondModel::apply(BondStore &bonds, const std::size_t begin, const std::size_t end,
                           ParticleStore &p, const MaterialTable &materials, const double dt,
                           const double time, std::vector<BrokenBond> &broken) const
  {
    BondGeometry geometry;
    for (std::size_t block_begin = begin; block_begin < end; block_begin += block_size)
      {
        const std::size_t n = std::min(block_size, end - block_begin);
        geometry.compute(bonds, block_begin, n, p);
        for (std::size_t k = 0; k < n; ++k)
          {
            BrokenBond newly_broken;
            if (apply_one(bonds, block_begin + k, p, materials, dt, time, geometry.separation[k],
                          geometry.distance[k], geometry.inverse_distance[k], newly_broken))
              broken.push_back(newly_broken);
          }
      }
  }

  void
  ParallelBondParameters::check() const
  {
    require_positive("bond/youngs_modulus", youngs_modulus, "Pa");
    require_in_range("bond/poisson_ratio", poisson_ratio, "", -1.0, Bound::open, 0.5, Bound::open);
    require_in_range("bond/radius_ratio", radius_ratio, "", 0.0, Bound::open, 1.0, Bound::closed);
    require_positive("bond/tensile_strength", tensile_strength, "Pa");
    require_positive("bond/shear_strength", shear_strength, "Pa");
    require_in_range("bond/formation_gap", formation_gap, "", 0.0, Bound::closed, 0.5, Bound::closed);
  }

  ParallelBondModel::ParallelBondModel(const ParallelBondParameters &parameters)
    : parameters_(parameters)
  {
    parameters_.check();
  }

  double
  ParallelBondModel::strain_energy(const BondStore &bonds, const std::size_t b,
                                   const ParticleStore &particles) const
  {
    if (bonds.state[b] != BondState::intact)
      return 0.0;
    // F_n^2/(2 kn A) + |F_s|^2/(2 ks A) + M_t^2/(2 ks J) + |M_b|^2/(2 kn I)
    const double rb_squared = bonds.radius[b] * bonds.radius[b];
    const double axial      = bonds.axial_stiffness[b];
    const double shear      = bonds.shear_stiffness[b];
    const double stretch =
      (particles.position[bonds.second[b]] - particles.position[bonds.first[b]]).norm() -
      bonds.length[b];
    return 0.5 * axial * stretch * stretch +
           bonds.shear_force_on_second[b].squaredNorm() / (2.0 * shear) +
           bonds.twisting_moment[b] * bonds.twisting_moment[b] / (shear * rb_squared) +
           bonds.bending_moment_on_second[b].squaredNorm() / (0.5 * axial * rb_squared);
  }

  void
  BondStore::add(std::uint32_t a, std::uint32_t b, const ParticleStore &particles,
                 const ParallelBondParameters &parameters)
  {
    if (a == b)
      throw InputError("a bond needs two different particles (slot " + std::to_string(a) + ")");
    if (a > b)
      std::swap(a, b);
    first.push_back(a);
    second.push_back(b);
    length.push_back((particles.position[b] - particles.position[a]).norm());
    const double rb = parameters.radius_ratio * std::min(particles.radius[a], particles.radius[b]);
    const double area_over_length = pi * rb * rb / length.back();
    radius.push_back(rb);
    axial_stiffness.push_back(parameters.youngs_modulus * area_over_length);
    shear_stiffness.push_back(parameters.youngs_modulus / (2.0 * (1.0 + parameters.poisson_ratio)) *
                              area_over_length);
    shear_force_on_second.push_back(Vec3::Zero());
    twisting_moment.push_back(0.0);
    bending_moment_on_second.push_back(Vec3::Zero());
    contact_history.push_back(Vec3::Zero());
    state.push_back(BondState::intact);
  }

  std::size_t
  BondStore::n_intact() const
  {
    return std::count(state.begin(), state.end(), BondState::intact);
  }

  std::size_t
  BondStore::memory_bytes() const
  {
    return (first.capacity() + second.capacity()) * sizeof(std::uint32_t) +
           (length.capacity() + radius.capacity() + axial_stiffness.capacity() +
            shear_stiffness.capacity() + twisting_moment.capacity()) * sizeof(double) +
           (shear_force_on_second.capacity() + bending_moment_on_second.capacity() +
            contact_history.capacity()) * sizeof(Vec3) +
           state.capacity();
  }

  void
  BondStore::remap(const std::vector<std::uint32_t> &old_to_new)
  {
    std::vector<std::uint32_t> kept;
    kept.reserve(size());
    for (std::size_t b = 0; b < size(); ++b)
      {
        const std::uint32_t a = old_to_new[first[b]];
        const std::uint32_t c = old_to_new[second[b]];
        if (a == invalid_slot || c == invalid_slot)
          continue;
        first[b]  = a;
        second[b] = c;
        if (a > c)
          {
            // Swapping the pair's roles: the force and bending moment on the new `second` are
            // minus those on the old one; the twist about the reversed axis keeps its sign.
            std::swap(first[b], second[b]);
            shear_force_on_second[b]    = -shear_force_on_second[b];
            bending_moment_on_second[b] = -bending_moment_on_second[b];
            contact_history[b]          = -contact_history[b];
          }
        kept.push_back(b);
      }
    std::stable_sort(kept.begin(), kept.end(), [this](const std::uint32_t x, const std::uint32_t y) {
      return first[x] < first[y] || (first[x] == first[y] && second[x] < second[y]);
    });
    keep_only(kept);
  }

  void
  BondStore::keep_only(const std::vector<std::uint32_t> &kept)
  {
    permute(first, kept);
    permute(second, kept);
    permute(length, kept);
    permute(radius, kept);
    permute(axial_stiffness, kept);
    permute(shear_stiffness, kept);
    permute(shear_force_on_second, kept);
    permute(twisting_moment, kept);
    permute(bending_moment_on_second, kept);
    permute(contact_history, kept);
    permute(state, kept);
  }

  std::vector<PairHistory>
  BondStore::remove_broken()
  {
    std::vector<PairHistory> handed_over;
    std::vector<std::uint32_t>   kept;
    kept.reserve(size());
    for (std::size_t b = 0; b < size(); ++b)
      if (state[b] == BondState::intact)
        kept.push_back(b);
      else
        handed_over.push_back({first[b], second[b], contact_history[b]});
    if (handed_over.empty())
      return handed_over;
    keep_only(kept);
    return handed_over;
  }

  void
  BondStore::archive_state(StateArchive &archive)
  {
    archive(first);
    archive(second);
    archive(length);
    archive(radius);
    archive(axial_stiffness);
    archive(shear_stiffness);
    archive(shear_force_on_second);
    archive(twisting_moment);
    archive(bending_moment_on_second);
    archive(contact_history);
    archive(state);
  }
} // namespace floe::dem
