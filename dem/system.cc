#include "dem/system.h"

#include "dem/checkpoint.h"
#include "dem/contact/particle_contact.h"
#include "dem/input_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <iterator>
#include <sstream>
#include <string>

namespace floe::dem
{
  namespace
  {
    /// For each of @p n particles, the number of particles in its piece: those it is joined to
    /// through intact bonds of @p bonds, itself included (union by size with path halving).
    std::vector<std::uint32_t>
    piece_sizes(const std::size_t n, const BondStore &bonds)
    {
      std::vector<std::uint32_t> parent(n), size(n, 1);
      std::iota(parent.begin(), parent.end(), 0u);
      const auto root = [&](std::uint32_t i) {
        while (parent[i] != i)
          i = parent[i] = parent[parent[i]];
        return i;
      };
      for (std::size_t b = 0; b < bonds.size(); ++b)
        {
          if (bonds.state[b] != BondState::intact)
            continue;
          std::uint32_t a = root(bonds.first[b]), c = root(bonds.second[b]);
          if (a == c)
            continue;
          if (size[a] < size[c])
            std::swap(a, c);
          parent[c] = a;
          size[a] += size[c];
        }
      std::vector<std::uint32_t> piece(n);
      for (std::uint32_t i = 0; i < n; ++i)
        piece[i] = size[root(i)];
      return piece;
    }

    /// v += dt/2 a and w += dt/2 alpha of particle @p i as its motion allows; one on its plate's
    /// face is not slowed below the plate's speed @p plate_speed [m/s].
    inline void
    half_kick(ParticleStore &p, const std::int64_t i, const double half_dt, const double plate_speed)
    {
      if (p.motion[i] == Motion::prescribed)
        return;
      const double pushed_speed = p.velocity[i].x();
      p.velocity[i] += (half_dt * p.inverse_mass[i]) * p.force[i];
      p.angular_velocity[i] += (half_dt * p.inverse_inertia[i]) * p.torque[i];
      if (p.motion[i] == Motion::pushed)
        p.velocity[i].x() = pushed_speed;
      else if (p.motion[i] == Motion::plate && p.position[i].x() <= p.plate_x[i])
        p.velocity[i].x() = std::max(p.velocity[i].x(), plate_speed);
    }

    /// Moves particle @p i's plate on by @p dt [s] at @p plate_speed [m/s]; a centre that got
    /// behind the plate's face is put back on it, with the plate's speed if it was slower (the
    /// plate pushes it, a contact that does not bounce); one ahead of it is left as it is.
    inline void
    stay_ahead_of_plate(ParticleStore &p, const std::int64_t i, const double dt, const double plate_speed)
    {
      p.plate_x[i] += dt * plate_speed;
      if (p.position[i].x() < p.plate_x[i])
        {
          p.position[i].x() = p.plate_x[i];
          p.velocity[i].x() = std::max(p.velocity[i].x(), plate_speed);
        }
    }

    /// The kind of a wall, for the scene check of a checkpoint.
    std::string
    wall_kind(const Wall &wall)
    {
      static const char *const kinds[] = {"plane", "cylinder", "triangle mesh"};
      static_assert(std::variant_size_v<Wall> == std::size(kinds));
      return kinds[wall.index()];
    }
  } // namespace

  BoxFace
  DomainBox::face_left(const Vec3 &x) const
  {
    std::size_t face      = 0;
    double      farthest  = -std::numeric_limits<double>::infinity();
    for (std::size_t axis = 0; axis < 3; ++axis)
      for (const auto &[side, beyond] : {std::pair{0, lower[axis] - x[axis]}, std::pair{1, x[axis] - upper[axis]}})
        if (beyond > farthest)
          {
            farthest = beyond;
            face     = 2 * axis + side;
          }
    return farthest > 0.0 ? static_cast<BoxFace>(face) : BoxFace::upper_x; // within the box: past the end beside the channel
  }

  void
  SystemParameters::check() const
  {
    if (!gravity.allFinite())
      throw InputError("parameter 'gravity' must be a finite vector [m/s^2]");
    require_non_negative(time_step_name, time_step, "s");
    require_in_range(time_step_fraction_name, time_step_fraction, "", 0.0, Bound::open, 1.0, Bound::closed);
    require_non_negative("skin", skin, "m");
    require_positive("max_impact_speed", max_impact_speed, "m/s");
    require_in_range("local_damping", local_damping, "", 0.0, Bound::closed, 1.0, Bound::open);
    if (domain)
      for (int axis = 0; axis < 3; ++axis)
        if (!(domain->upper[axis] > domain->lower[axis]))
          {
            std::ostringstream message;
            message << "parameter 'domain': the upper corner (" << domain->upper.transpose()
                    << ") m must exceed the lower corner (" << domain->lower.transpose()
                    << ") m along every axis";
            throw InputError(message.str());
          }
    if (domain && domain->beside_upper_x != std::numeric_limits<double>::infinity()) // -inf and NaN refused too
      {
        require_in_range("domain's end beside the channel", domain->beside_upper_x, "m", domain->lower.x(), Bound::open,
                         domain->upper.x(), Bound::closed);
        require_positive("domain's channel half width", domain->channel_half_width, "m");
      }
  }

  System::System(ParticleStore particles, MaterialTable materials, const SystemParameters &parameters)
    : particles_(std::move(particles))
    , materials_(std::move(materials))
    , parameters_(parameters)
  {
    parameters_.check();
  }

  void
  System::add_bonds(const ParallelBondParameters &parameters)
  {
    if (initialized_)
      throw std::logic_error("System::add_bonds() after initialize()");
    bond_model_.emplace(parameters);
  }

  void
  System::add_wall(Wall wall)
  {
    std::visit([&](auto &w) { w.prepare(materials_); }, wall);
    walls_.push_back(std::move(wall));
  }

  void
  System::set_water(const WaterParameters &water)
  {
    water_         = water;
    water_->gravity = parameters_.gravity; // one gravity for the whole scene
    water_->check();
  }

  void
  System::add_point_load(const std::uint32_t particle_id, const Vec3 &load)
  {
    if (!load.allFinite())
      throw InputError("a point load on particle " + std::to_string(particle_id) + " is not finite");
    point_loads_.emplace_back(particle_id, load);
  }

  std::uint32_t
  System::slot_of(const std::uint32_t particle_id) const
  {
    return particle_id < slot_of_id_.size() ? slot_of_id_[particle_id] : invalid_slot;
  }

  void
  System::initialize()
  {
    if (particles_.empty())
      throw InputError("the scene has no particles: add a sheet, a beam or a particle file");
    double sum_diameters = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
      {
        require_positive("particle radius", particles_.radius[i], "m");
        if (particles_.material[i] >= materials_.n_materials())
          throw InputError("particle " + std::to_string(particles_.id[i]) + " has material " +
                           std::to_string(particles_.material[i]) + ", but the scene defines " +
                           std::to_string(materials_.n_materials()) + " materials");
        sum_diameters += 2.0 * particles_.radius[i];
      }
    skin_ = parameters_.skin > 0.0 ? parameters_.skin : 0.1 * sum_diameters / particles_.size();

    rebuild();
    if (bond_model_)
      {
        form_bonds();
        rebuild(); // so that the bonded pairs leave the contact search
      }
    n_bonds_initial_ = bonds_.size();

    limits_ = compute_time_step_limits(particles_, materials_, &bonds_, walls_,
                                       parameters_.max_impact_speed);
    dt_ = parameters_.time_step > 0.0 ? parameters_.time_step : parameters_.time_step_fraction * limits_.bound;
    limits_.check(dt_, parameters_.time_step_name);

    compute_forces();
    initialized_ = true;
  }

  // Bonds form between the pairs of the neighbour list whose gap is below the formation
  // tolerance (physics.md section 3). The list's pairs come in increasing first slot, so the
  // bonds come out sorted as the BondStore requires.
  void
  System::form_bonds()
  {
    const ParallelBondParameters &bond = bond_model_->parameters();
    for (std::uint32_t i = 0; i < particles_.size(); ++i)
      for (std::uint32_t k = neighbours_.pair_begin[i]; k < neighbours_.pair_begin[i + 1]; ++k)
        {
          const std::uint32_t j = neighbours_.partner[k];
          if (bond.touches((particles_.position[j] - particles_.position[i]).norm(),
                           particles_.radius[i] + particles_.radius[j]))
            bonds_.add(i, j, particles_, bond);
        }
  }

  // The batch joins the store and the search; its bonds are sorted in, and a second rebuild
  // takes the new bonded pairs out of the contact search, as at set-up. Two rebuilds per batch:
  // a row of an inflow every few thousand steps.
  void
  System::add_particles(const ParticleStore &batch, const std::vector<BondedPair> &pairs)
  {
    if (!initialized_)
      throw std::logic_error("System::add_particles() before initialize()");
    if (!bond_model_ && !pairs.empty())
      throw std::logic_error("System::add_particles(): bonds asked for in a scene without a bond model");
    for (std::size_t k = 0; k < batch.size(); ++k)
      if (batch.material[k] >= materials_.n_materials())
        throw InputError("an added particle has material " + std::to_string(batch.material[k]) +
                         ", but the scene defines " + std::to_string(materials_.n_materials()) + " materials");
    const std::size_t n_before_batch = particles_.size();
    PlacesTaken       taken          = places_taken(batch);
    particles_.append(batch);
    n_added_ += batch.size();
    std::vector<std::uint32_t> kept(n_before_batch);
    std::iota(kept.begin(), kept.end(), 0u);
    for (std::size_t k = 0; k < batch.size(); ++k)
      if (!taken.by_sheet[k])
        kept.push_back(n_before_batch + k);
    n_left_out_ += particles_.size() - kept.size();
    if (kept.size() < particles_.size())
      particles_.reorder(kept); // the slots before the batch's stay as they are
    n_replaced_ += std::count(taken.replaced.begin(), taken.replaced.end(), true);
    taken.replaced.resize(particles_.size(), false);
    position_at_build_.resize(particles_.size(), Vec3::Zero());
    rebuild(taken.replaced);
    if (pairs.empty())
      return;
    const std::size_t n_before = bonds_.size();
    for (const auto &[a, b] : pairs)
      {
        const std::uint32_t i = slot_of(a), j = slot_of(b);
        if (i == invalid_slot || j == invalid_slot)
          {
            refuse_missing_pair(a, b, i, j);
            continue;
          }
        // Not ParallelBondParameters::touches(), the set-up's criterion: a strained sheet's
        // pairs are apart by more than its formation gap, and some overlap.
        const double sum_radii = particles_.radius[i] + particles_.radius[j];
        const double distance  = (particles_.position[j] - particles_.position[i]).norm();
        const double gap_strain = distance / sum_radii - 1.0;
        if (gap_strain >= -named_bond_strain_limit && gap_strain <= named_bond_gap_limit)
          bonds_.add(i, j, particles_, bond_model_->parameters());
        else
          refused_bonds_.push_back(
            {a, b, time_, 0.5 * (particles_.position[i] + particles_.position[j]), gap_strain});
      }
    n_bonds_added_ += bonds_.size() - n_before;
    std::vector<std::uint32_t> same_slots(particles_.size());
    std::iota(same_slots.begin(), same_slots.end(), 0u);
    bonds_.remap(same_slots);
    rebuild();
  }

  void
  System::refuse_missing_pair(const std::uint32_t id_a, const std::uint32_t id_b, const std::uint32_t i,
                              const std::uint32_t j)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Vec3   at  = i != invalid_slot ? particles_.position[i]
                             : j != invalid_slot ? particles_.position[j]
                                                 : Vec3(nan, nan, nan);
    refused_bonds_.push_back({id_a, id_b, time_, at, nan});
  }

  System::PlacesTaken
  System::places_taken(const ParticleStore &batch) const
  {
    PlacesTaken taken{std::vector<bool>(batch.size(), false), std::vector<bool>(particles_.size(), false)};
    if (batch.empty())
      return taken;
    double low = HUGE_VAL, high = -HUGE_VAL, largest_radius = 0.0;
    for (std::size_t k = 0; k < batch.size(); ++k)
      {
        low            = std::min(low, batch.position[k].x());
        high           = std::max(high, batch.position[k].x());
        largest_radius = std::max(largest_radius, batch.radius[k]);
      }
    // A piece smaller than the batch (a row of the sheet's width, in every layer) cannot be the
    // sheet the batch joins: it is rubble. Without a bond model nothing is loose: every sphere
    // is the scene's.
    const std::vector<std::uint32_t> piece = piece_sizes(particles_.size(), bonds_);
    const auto loose = [&](const std::size_t i) { return has_bonds() && piece[i] < batch.size(); };
    std::vector<std::pair<std::size_t, std::size_t>> loose_in_place; // (system particle, batch particle)
    for (std::size_t i = 0; i < particles_.size(); ++i)
      {
        const double x = particles_.position[i].x(), reach = largest_radius + particles_.radius[i];
        if (x < low - reach || x > high + reach)
          continue;
        for (std::size_t k = 0; k < batch.size(); ++k)
          {
            const double closest = (1.0 - named_bond_strain_limit) * (batch.radius[k] + particles_.radius[i]);
            if ((batch.position[k] - particles_.position[i]).squaredNorm() >= closest * closest)
              continue;
            if (loose(i))
              loose_in_place.emplace_back(i, k);
            else
              taken.by_sheet[k] = true;
          }
      }
    for (const auto &[i, k] : loose_in_place)
      if (!taken.by_sheet[k])
        taken.replaced[i] = true;
    return taken;
  }

  void
  System::step()
  {
    n_particle_steps_ += particles_.size();
    kick_and_drift();
    for (Wall &wall : walls_)
      std::visit([&](auto &w) { w.move(dt_); }, wall);
    time_ += dt_;
    ++n_steps_;
    if (needs_rebuild())
      rebuild();
    compute_forces();
    kick();
  }

  // Velocity Verlet, first half (physics.md section 1): v += dt/2 a, w += dt/2 alpha, x += dt v.
  // Prescribed particles keep their velocity, pushed ones its x component; a particle behind a
  // plate is kept from falling behind the plate's face. The same pass measures the largest displacement
  // since the last rebuild and catches a state that is no longer finite.
  void
  System::kick_and_drift()
  {
    const double  half_dt = 0.5 * dt_;
    double        max_squared = 0.0;
    std::int64_t  n_non_finite = 0;
    ParticleStore &p = particles_;
    const std::int64_t n = p.size();
#pragma omp parallel for schedule(static) reduction(max : max_squared) reduction(+ : n_non_finite) \
  if (n >= min_particles_for_threads)
    for (std::int64_t i = 0; i < n; ++i)
      {
        half_kick(p, i, half_dt, plate_speed_);
        p.position[i] += dt_ * p.velocity[i];
        if (p.motion[i] == Motion::plate)
          stay_ahead_of_plate(p, i, dt_, plate_speed_);
        const double squared = (p.position[i] - position_at_build_[i]).squaredNorm();
        n_non_finite += !std::isfinite(squared);
        max_squared = std::max(max_squared, squared);
      }
    if (n_non_finite > 0)
      throw_instability(n_non_finite);
    max_displacement_squared_ = max_squared;
  }

  // Where the instability is: the first particle whose position is no longer finite, where it was
  // at the last neighbour-list build, and its intact bonds (their number, and the shortest
  // formation length against the pair's sum of radii: a bond formed short is stiffer than the
  // lattice's bonds the bound was computed for).
  void
  System::throw_instability(const std::int64_t n_non_finite) const
  {
    const ParticleStore &p = particles_;
    std::size_t          i = 0; // found by the test of kick_and_drift(), so i < p.size()
    while (std::isfinite((p.position[i] - position_at_build_[i]).squaredNorm()))
      ++i;
    std::size_t n_intact = 0;
    double      shortest = HUGE_VAL;
    for (std::size_t b = 0; b < bonds_.size(); ++b)
      if (bonds_.state[b] == BondState::intact && (bonds_.first[b] == i || bonds_.second[b] == i))
        {
          ++n_intact;
          const double sum_radii = p.radius[bonds_.first[b]] + p.radius[bonds_.second[b]];
          shortest = std::min(shortest, 1.0 / (bonds_.inverse_length[b] * sum_radii));
        }
    const Vec3        &x = position_at_build_[i];
    std::ostringstream message;
    message << "unstable run at step " << n_steps_ + 1 << ", time " << time_ + dt_ << " s: "
            << n_non_finite << " particle(s) reached a non-finite position, the first particle "
            << p.id[i] << " (at " << x.x() << ", " << x.y() << ", " << x.z()
            << " m at the last neighbour-list build; " << n_intact << " intact bond(s)";
    if (n_intact > 0)
      message << ", the shortest formed at " << shortest << " of the sum of the radii";
    message << "). The time step is " << dt_ << " s, the computed bound " << limits_.bound << " s ("
            << limits_.binding << "), the largest step " << limits_.largest
            << " s; reduce " << parameters_.time_step_name << ", or check the forces of the scene";
    throw InstabilityError(message.str());
  }

  // Velocity Verlet, second half: v += dt/2 a(t + dt), w += dt/2 alpha(t + dt).
  void
  System::kick()
  {
    const double  half_dt = 0.5 * dt_;
    ParticleStore &p = particles_;
    const std::int64_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::int64_t i = 0; i < n; ++i)
      half_kick(p, i, half_dt, plate_speed_);
  }

  std::size_t
  System::n_dropped_particles() const
  {
    return std::accumulate(n_dropped_.begin(), n_dropped_.end(), std::size_t(0));
  }

  bool
  System::needs_rebuild() const
  {
    if (max_displacement_squared_ > 0.25 * skin_ * skin_)
      return true;
    for (const Wall &wall : walls_)
      if (std::visit([&](const auto &w) { return w.needs_update(skin_); }, wall))
        return true;
    return false;
  }

  // A rebuild: broken bonds hand their pairs to the contact search, escaped particles (and
  // those to drop) are dropped, the rest sorted by cell; bonds, histories and walls follow the
  // new slots.
  void
  System::rebuild(const std::vector<bool> &drop)
  {
    std::vector<PairHistory> histories;
    neighbours_.collect_histories(histories);
    for (const PairHistory &h : bonds_.remove_broken())
      histories.push_back(h);

    std::vector<bool> keep(particles_.size(), true);
    for (std::size_t i = 0; i < drop.size(); ++i)
      keep[i] = !drop[i];
    if (parameters_.domain)
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (keep[i] && !parameters_.domain->contains(particles_.position[i]))
          {
            keep[i]         = false;
            const auto face = static_cast<std::size_t>(parameters_.domain->face_left(particles_.position[i]));
            ++n_dropped_[face];
            last_dropped_[face] = DroppedParticle{particles_.id[i], time_, particles_.position[i], particles_.velocity[i]};
          }

    const std::vector<std::uint32_t> new_to_old = neighbours_.sort_order(particles_, skin_, keep);
    std::vector<std::uint32_t> old_to_new(particles_.size(), invalid_slot);
    for (std::uint32_t k = 0; k < new_to_old.size(); ++k)
      old_to_new[new_to_old[k]] = k;

    particles_.reorder(new_to_old);
    bonds_.remap(old_to_new);
    std::vector<PairHistory> remapped;
    remapped.reserve(histories.size());
    for (const PairHistory &h : histories)
      {
        const std::uint32_t a = old_to_new[h.first], b = old_to_new[h.second];
        if (a == invalid_slot || b == invalid_slot)
          continue;
        // delta_t is the displacement of `first` relative to `second`: a swap reverses it.
        remapped.push_back(a < b ? PairHistory{a, b, h.tangential_displacement}
                                 : PairHistory{b, a, -h.tangential_displacement});
      }
    neighbours_.build(particles_, skin_, bonds_, std::move(remapped));
    for (Wall &wall : walls_)
      std::visit([&](auto &w) { w.update_candidates(particles_, skin_, old_to_new); }, wall);

    slot_of_id_.assign(slot_of_id_.size(), invalid_slot);
    for (std::uint32_t k = 0; k < particles_.size(); ++k)
      {
        if (particles_.id[k] >= slot_of_id_.size())
          slot_of_id_.resize(particles_.id[k] + 1, invalid_slot);
        slot_of_id_[particles_.id[k]] = k;
      }
    position_at_build_        = particles_.position;
    max_displacement_squared_ = 0.0;
    broken_per_slab_.resize(neighbours_.slabs().size());
    ++n_rebuilds_;
  }

  void
  System::compute_forces()
  {
    add_body_forces();
    if (water_)
      add_water_forces(particles_, *water_);
    add_pair_and_bond_forces();
    for (Wall &wall : walls_)
      std::visit([&](auto &w) { w.add_forces(particles_, dt_); }, wall);
    if (parameters_.local_damping > 0.0)
      apply_local_damping();
  }

  // Cundall's local damping: F_k -= alpha |F_k| sign(v_k) per component, likewise for the torque.
  void
  System::apply_local_damping()
  {
    ParticleStore &p = particles_;
    const double   alpha = parameters_.local_damping;
    const auto damp = [alpha](Vec3 &f, const Vec3 &v) {
      for (int k = 0; k < 3; ++k)
        f[k] -= alpha * std::abs(f[k]) * ((v[k] > 0.0) - (v[k] < 0.0));
    };
    const std::int64_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::int64_t i = 0; i < n; ++i)
      {
        damp(p.force[i], p.velocity[i]);
        damp(p.torque[i], p.angular_velocity[i]);
      }
  }

  // Gravity, and the reset of this step's sums.
  void
  System::add_body_forces()
  {
    ParticleStore &p = particles_;
    const Vec3     g = parameters_.gravity;
    const std::int64_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::int64_t i = 0; i < n; ++i)
      {
        p.force[i]  = p.mass[i] * g;
        p.torque[i] = Vec3::Zero();
      }
    for (const auto &[particle_id, load] : point_loads_)
      if (const std::uint32_t slot = slot_of(particle_id); slot != invalid_slot)
        p.force[slot] += load;
  }

  // Pair contacts and bonds, slab by slab: the even slabs in parallel, then the odd ones (see
  // neighbour_list.h), so that no two threads write the same particle and the result does not
  // depend on the thread count.
  void
  System::add_pair_and_bond_forces()
  {
    const std::vector<SlotRange> &slabs   = neighbours_.slabs();
    const std::int64_t            n_slabs = slabs.size();
    const std::int64_t            n       = particles_.size();
    std::visit(
      [&](const auto &contact) {
#pragma omp parallel if (n >= min_particles_for_threads)
        for (std::int64_t colour = 0; colour < 2; ++colour)
          {
#pragma omp for schedule(dynamic, 1)
            for (std::int64_t s = colour; s < n_slabs; s += 2)
              add_slab_forces(slabs[s], contact, broken_per_slab_[s]);
          }
      },
      materials_.pairs());
    for (std::vector<BrokenBond> &broken : broken_per_slab_)
      {
        broken_bonds_.insert(broken_bonds_.end(), broken.begin(), broken.end());
        broken.clear();
      }
  }

  // The slab's pair contacts, then its bonds (those whose first slot lies in it) in one call,
  // so that the bond kernel works on long runs of bonds; @p contact is the law and its pair
  // coefficients.
  template <class Law>
  void
  System::add_slab_forces(const SlotRange &slab, const LawTable<Law> &contact,
                          std::vector<BrokenBond> &newly_broken)
  {
    ParticleStore &p = particles_;
    NeighbourList &list = neighbours_;
    const std::vector<std::uint32_t> &bond_begin = list.bond_begin();
    for (std::uint32_t i = slab.begin; i < slab.end; ++i)
      {
        const Vec3  &xi = p.position[i];
        const double ri = p.radius[i];
        const std::uint8_t mi = p.material[i];
        for (std::uint32_t k = list.pair_begin[i]; k < list.pair_begin[i + 1]; ++k)
          {
            const std::uint32_t j = list.partner[k];
            const Vec3   separation = p.position[j] - xi;
            const double squared    = separation.squaredNorm();
            const double reach      = ri + p.radius[j];
            if (squared >= reach * reach)
              {
                list.history[k].setZero();
                continue;
              }
            add_particle_contact(p, i, j, separation, std::sqrt(squared), contact.law,
                                 contact(mi, p.material[j]), dt_, list.history[k]);
          }
      }
    if (bond_model_)
      bond_model_->apply(bonds_, bond_begin[slab.begin], bond_begin[slab.end], p, contact, dt_,
                         time_, newly_broken);
  }

  Energy
  System::energy() const
  {
    Energy e;
    const ParticleStore &p = particles_;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        e.translational += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        e.rotational += 0.5 / p.inverse_inertia[i] * p.angular_velocity[i].squaredNorm();
      }
    std::visit(
      [&](const auto &contact) {
        const auto normal_energy = [&](const std::uint32_t i, const std::uint32_t j) {
          const double overlap =
            p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
          if (overlap <= 0.0)
            return 0.0;
          const double r_star = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
          const double m_star = 1.0 / (p.inverse_mass[i] + p.inverse_mass[j]);
          return contact.law.normal_energy(contact(p.material[i], p.material[j]), r_star, m_star,
                                           overlap);
        };
        for (std::uint32_t i = 0; i + 1 < neighbours_.pair_begin.size(); ++i)
          for (std::uint32_t k = neighbours_.pair_begin[i]; k < neighbours_.pair_begin[i + 1]; ++k)
            e.contact += normal_energy(i, neighbours_.partner[k]);
        for (std::size_t b = 0; b < bonds_.size(); ++b)
          e.contact += normal_energy(bonds_.first[b], bonds_.second[b]);
      },
      materials_.pairs());
    if (bond_model_)
      for (std::size_t b = 0; b < bonds_.size(); ++b)
        e.bond += bond_model_->strain_energy(bonds_, b, p);
    return e;
  }

  std::size_t
  System::memory_bytes() const
  {
    return particles_.memory_bytes() + bonds_.memory_bytes() + neighbours_.memory_bytes() +
           position_at_build_.capacity() * sizeof(Vec3);
  }

  void
  System::save_state(std::ostream &out) const
  {
    if (!initialized_)
      throw std::logic_error("System::save_state() before initialize()");
    StateArchive archive = StateArchive::writer(out);
    // A writing archive only reads the fields: one list of them serves both directions.
    const_cast<System &>(*this).archive_state(archive);
  }

  void
  System::load_state(std::istream &in)
  {
    if (!initialized_)
      throw std::logic_error("System::load_state() before initialize()");
    StateArchive archive = StateArchive::reader(in);
    archive_state(archive);
    broken_per_slab_.assign(neighbours_.slabs().size(), {});
  }

  // The scene section comes first, so that a checkpoint of another scene is refused before
  // anything changes. What the scene sets up (materials, bond model, water, parameters, the
  // walls' geometry and coefficients) is the caller's to rebuild, and the time-step limits follow
  // from it; max_displacement_squared_ and the neighbour list's grid are rebuilt before use, but
  // the former is kept so that the state is whole between steps.
  void
  System::archive_state(StateArchive &archive)
  {
    archive.section("scene", [&] { archive_scene(archive); });
    archive.section("time", [&] {
      archive(time_);
      archive(n_steps_);
      archive(n_particle_steps_);
      archive(n_dropped_);
      archive(n_rebuilds_);
      archive(n_added_);
      archive(n_bonds_added_);
      archive(n_left_out_);
      archive(n_replaced_);
      archive(plate_speed_);
    });
    archive.section("particles", [&] {
      particles_.archive_state(archive);
      archive(slot_of_id_);
      archive(point_loads_);
    });
    archive.section("bonds", [&] {
      bonds_.archive_state(archive);
      archive(broken_bonds_);
      archive(refused_bonds_);
    });
    archive.section("neighbour list", [&] {
      neighbours_.archive_state(archive);
      archive(position_at_build_);
      archive(max_displacement_squared_);
    });
    for (std::size_t w = 0; w < walls_.size(); ++w)
      archive.section("wall " + std::to_string(w), [&] {
        std::visit([&](auto &wall) { wall.archive_state(archive); }, walls_[w]);
      });
  }

  void
  System::archive_scene(StateArchive &archive)
  {
    archive.same<std::uint64_t>(particles_.size() + n_dropped_particles() + n_left_out_ + n_replaced_ - n_added_,
                                "the number of particles at the start");
    archive.same<std::uint64_t>(n_bonds_initial_, "the number of bonds formed");
    archive.same<std::uint64_t>(materials_.n_materials(), "the number of materials");
    archive.same(materials_.contact_law(), "the contact law");
    archive.same(dt_, "the time step [s]");
    archive.same(skin_, "the skin [m]");
    archive.same<std::uint64_t>(walls_.size(), "the number of walls");
    for (std::size_t w = 0; w < walls_.size(); ++w)
      {
        const std::string name = std::visit([](const auto &x) { return x.name(); }, walls_[w]);
        const std::string wall = "wall " + std::to_string(w) + " ('" + name + "')";
        archive.same(wall_kind(walls_[w]), "the kind of " + wall);
        if (const auto *mesh = std::get_if<TriangleMeshWall>(&walls_[w]))
          {
            archive.same<std::uint64_t>(mesh->vertices().size(),
                                        "the number of vertices of " + wall);
            archive.same<std::uint64_t>(mesh->triangles().size(),
                                        "the number of triangles of " + wall);
          }
      }
  }
} // namespace floe::dem
