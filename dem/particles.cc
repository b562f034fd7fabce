#include "dem/particles.h"

#include "dem/checkpoint.h"
#include "dem/permute.h"

#include <cmath>

namespace floe::dem
{
  std::size_t
  ParticleStore::add(const Vec3 &x, const double r, const double density, const std::uint8_t mat,
                     const Vec3 &v)
  {
    const double m = density * (4.0 / 3.0) * M_PI * r * r * r;
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(m);
    inverse_mass.push_back(1.0 / m);
    inverse_inertia.push_back(1.0 / (0.4 * m * r * r));
    material.push_back(mat);
    motion.push_back(Motion::free);
    plate_x.push_back(0.0);
    id.push_back(next_id_++);
    n_broken_bonds.push_back(0);
    return size() - 1;
  }

  void
  ParticleStore::drive(const std::size_t i, const Motion m)
  {
    motion[i] = m;
    if (m == Motion::plate)
      plate_x[i] = position[i].x();
  }

  void
  ParticleStore::append(const ParticleStore &other)
  {
    const auto extend = [](auto &to, const auto &from) { to.insert(to.end(), from.begin(), from.end()); };
    extend(position, other.position);
    extend(velocity, other.velocity);
    extend(angular_velocity, other.angular_velocity);
    extend(radius, other.radius);
    extend(mass, other.mass);
    extend(inverse_mass, other.inverse_mass);
    extend(inverse_inertia, other.inverse_inertia);
    extend(material, other.material);
    extend(motion, other.motion);
    extend(plate_x, other.plate_x);
    force.resize(size(), Vec3::Zero());
    torque.resize(size(), Vec3::Zero());
    n_broken_bonds.resize(size(), 0);
    for (std::size_t k = 0; k < other.size(); ++k)
      id.push_back(next_id_++);
  }

  void
  ParticleStore::reorder(const std::vector<std::uint32_t> &new_to_old)
  {
    permute(position, new_to_old);
    permute(velocity, new_to_old);
    permute(angular_velocity, new_to_old);
    permute(force, new_to_old);
    permute(torque, new_to_old);
    permute(radius, new_to_old);
    permute(mass, new_to_old);
    permute(inverse_mass, new_to_old);
    permute(inverse_inertia, new_to_old);
    permute(material, new_to_old);
    permute(motion, new_to_old);
    permute(plate_x, new_to_old);
    permute(id, new_to_old);
    permute(n_broken_bonds, new_to_old);
  }

  void
  ParticleStore::archive_state(StateArchive &archive)
  {
    archive(position);
    archive(velocity);
    archive(angular_velocity);
    archive(force);
    archive(torque);
    archive(radius);
    archive(mass);
    archive(inverse_mass);
    archive(inverse_inertia);
    archive(material);
    archive(motion);
    archive(plate_x);
    archive(id);
    archive(n_broken_bonds);
    archive(next_id_);
  }

  std::size_t
  ParticleStore::memory_bytes() const
  {
    return (position.capacity() + velocity.capacity() + angular_velocity.capacity() +
            force.capacity() + torque.capacity()) * sizeof(Vec3) +
           (radius.capacity() + mass.capacity() + inverse_mass.capacity() +
            inverse_inertia.capacity() + plate_x.capacity()) * sizeof(double) +
           material.capacity() + motion.capacity() + id.capacity() * sizeof(std::uint32_t) +
           n_broken_bonds.capacity() * sizeof(std::uint16_t);
  }
} // namespace floe::dem
