#include "dem/bond/parallel_bond.h"

#include "dem/checkpoint.h"
#include "dem/contact/particle_contact.h"
#include "dem/input_error.h"
#include "dem/permute.h"

#include <algorithm>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

namespace floe::dem
{
  namespace
  {
    /// Bonds per block of ParallelBondModel::apply().
    constexpr std::size_t block_size = 128;

    /// How many bonds ahead the gather asks for the second particle's motion [-]. The second
    /// particles of a run of bonds lie up to a lattice column ahead of the first, so the gather
    /// reads their motion first in the step; perf showed it waiting on those reads. (Measured
    /// on the bonded sheet: 7.4 M particle-steps/s against 6.9 M without; 16 and 48 bonds
    /// ahead did the same, and asking for the force and torque too was slower.)
    constexpr std::size_t prefetch_distance = 48;

    /// Asks the memory system for the position, velocity and angular velocity of particle @p j.
    inline void
    prefetch_motion(const ParticleStore &p, const std::uint32_t j)
    {
      __builtin_prefetch(p.position[j].data());
      __builtin_prefetch(p.velocity[j].data());
      __builtin_prefetch(p.angular_velocity[j].data());
    }

    template <class T>
    using Lanes = T[block_size];
    /// A vector per lane, stored as three lanes of components.
    using Lanes3 = double[3][block_size];

    static_assert(sizeof(Vec3) == 3 * sizeof(double), "the bond state is read as plain doubles");

    inline LaneVec3
    lane(const Lanes3 &a, const std::size_t k)
    {
      return {a[0][k], a[1][k], a[2][k]};
    }
    inline Vec3 vec3(const Lanes3 &a, const std::size_t k) { return {a[0][k], a[1][k], a[2][k]}; }

    inline void
    set_lane(Lanes3 &a, const std::size_t k, const LaneVec3 &v)
    {
      a[0][k] = v.x;
      a[1][k] = v.y;
      a[2][k] = v.z;
    }

    inline void
    set_lane(Lanes3 &a, const std::size_t k, const Vec3 &v)
    {
      set_lane(a, k, LaneVec3{v[0], v[1], v[2]});
    }

    /// The vector of bond @p k of an array of Vec3 (x, y, z interleaved) seen as plain doubles.
    inline LaneVec3
    interleaved(const double *a, const std::size_t k)
    {
      return {a[3 * k], a[3 * k + 1], a[3 * k + 2]};
    }

    inline void
    set_interleaved(double *a, const std::size_t k, const LaneVec3 &v)
    {
      a[3 * k]     = v.x;
      a[3 * k + 1] = v.y;
      a[3 * k + 2] = v.z;
    }

    /// The distance from particle i's centre to the bond's centre, along the normal: the middle
    /// of the gap between the two surfaces, the same point seen from either particle
    /// (swap-symmetric) [m].
    inline double
    centre_distance(const double radius_i, const double radius_j, const double distance)
    {
      return radius_i + 0.5 * (distance - radius_i - radius_j);
    }

    /// One block of bonds, bond k of the block in lane k: what the bond law needs of its two
    /// particles, gathered from the ParticleStore, and what it gives back to them. Gathering
    /// first lets the law run over the lanes as one vectorised loop; the sums into the particles
    /// come after it, bond by bond, because two bonds of a block may share a particle. The
    /// pair's coefficients of the contact law @p Law (plain doubles) are kept one array per field.
    template <class Law>
    struct BondLanes
    {
      using Coefficients = typename Law::Coefficients;
      static constexpr std::size_t n_coefficients = sizeof(Coefficients) / sizeof(double);
      static_assert(std::is_trivially_copyable_v<Coefficients> &&
                      sizeof(Coefficients) == n_coefficients * sizeof(double),
                    "a contact law's coefficients are plain doubles");

      // Gathered from the particles.
      Lanes3        separation;          ///< x_j - x_i [m]
      Lanes3        velocity_difference; ///< v_j - v_i [m/s]
      Lanes3        spin_i, spin_j;      ///< w_i, w_j [rad/s]
      Lanes<double> radius_i, radius_j;  ///< [m]
      Lanes<double> inverse_mass_i, inverse_mass_j; ///< [1/kg]
      double        coefficients[n_coefficients][block_size]; ///< field f of lane k at [f][k]
      // Given back.
      Lanes3        force_on_j;             ///< [N]; i gets minus it
      Lanes3        torque_on_i, torque_on_j; ///< [N m]
      // 64-bit, as the doubles: a narrower type would make the compiler take 8 times as many
      // bonds per vector iteration, far more than the registers hold.
      Lanes<std::int64_t> state;   ///< the bond's BondState at the start of the step
      Lanes<std::int64_t> failure; ///< a BondState: broken in this step, or intact

      /// Fills lanes [0, n) from bonds begin, begin + 1, ...; the coefficients only where the
      /// scene has several particle materials (with one, fill_coefficients() set them once).
      void
      gather(const BondStore &bonds, const std::size_t begin, const std::size_t n,
             const ParticleStore &p, const LawTable<Law> &table)
      {
        for (std::size_t k = 0; k < n; ++k)
          {
            const std::uint32_t i = bonds.first[begin + k];
            const std::uint32_t j = bonds.second[begin + k];
            if (begin + k + prefetch_distance < bonds.size())
              prefetch_motion(p, bonds.second[begin + k + prefetch_distance]);
            set_lane(separation, k, Vec3(p.position[j] - p.position[i]));
            set_lane(velocity_difference, k, Vec3(p.velocity[j] - p.velocity[i]));
            set_lane(spin_i, k, p.angular_velocity[i]);
            set_lane(spin_j, k, p.angular_velocity[j]);
            state[k]          = static_cast<std::int64_t>(bonds.state[begin + k]);
            radius_i[k]       = p.radius[i];
            radius_j[k]       = p.radius[j];
            inverse_mass_i[k] = p.inverse_mass[i];
            inverse_mass_j[k] = p.inverse_mass[j];
          }
        if (table.n_columns > 1)
          for (std::size_t k = 0; k < n; ++k)
            set_coefficients(k, table(p.material[bonds.first[begin + k]],
                                      p.material[bonds.second[begin + k]]));
      }

      /// Sets every lane's coefficients to those of the scene's one material pair.
      void
      fill_coefficients(const LawTable<Law> &table)
      {
        double fields[n_coefficients];
        std::memcpy(fields, &table(0, 0), sizeof(fields));
        for (std::size_t f = 0; f < n_coefficients; ++f)
          for (std::size_t k = 0; k < block_size; ++k)
            coefficients[f][k] = fields[f];
      }

      void
      set_coefficients(const std::size_t k, const Coefficients &c)
      {
        double fields[n_coefficients];
        std::memcpy(fields, &c, sizeof(c));
        for (std::size_t f = 0; f < n_coefficients; ++f)
          coefficients[f][k] = fields[f];
      }

      /// The coefficients of lane @p k, field by field in their order of declaration.
      Coefficients
      lane_coefficients(const std::size_t k) const
      {
        return lane_coefficients(k, std::make_index_sequence<n_coefficients>());
      }

      template <std::size_t... f>
      Coefficients
      lane_coefficients(const std::size_t k, std::index_sequence<f...>) const
      {
        return Coefficients{coefficients[f][k]...};
      }
    };

    /// The state that a bond's loads give it (physics.md 3): broken in tension + bending when
    /// sigma = F_n/A + |M_b| Rb/I >= sigma_max, in shear + twist when tau = |F_s|/A + |M_t| Rb/J
    /// >= tau_max (the mode whose ratio, >= 1 breaks, is larger), else intact. F_n is signed, or
    /// |F_n| with @p absolute_normal_force (ParallelBondParameters). Both sides are multiplied by
    /// A, with A Rb / I = 4 / Rb and A Rb / J = 2 / Rb.
    inline std::int64_t
    failure_state(const double normal_force, const LaneVec3 &shear, const double twist,
                  const LaneVec3 &bending, const double rb, const double tensile_strength,
                  const double shear_strength, const bool absolute_normal_force)
    {
      const double area             = pi * rb * rb;
      const double inverse_rb       = 1.0 / rb;
      const double axial_part       = absolute_normal_force ? std::abs(normal_force) : normal_force;
      const double tensile          = axial_part + 4.0 * inverse_rb * bending.norm();
      const double shearing         = shear.norm() + 2.0 * inverse_rb * std::abs(twist);
      const double tensile_capacity = tensile_strength * area;
      const double shear_capacity   = shear_strength * area;
      if (tensile < tensile_capacity && shearing < shear_capacity)
        return static_cast<std::int64_t>(BondState::intact);
      return static_cast<std::int64_t>(tensile * shear_capacity >= shearing * tensile_capacity
                                         ? BondState::broken_tension
                                         : BondState::broken_shear);
    }

    /// The bond law of physics.md section 3 and the pair's contact by @p law, lane by lane over
    /// the @p n bonds from @p begin: reads the gathered lanes and the bonds' shear force, moments and
    /// contact history, writes those back and the loads and failures into the lanes. With
    /// @p with_rolling the contact adds its rolling resistance, with @p with_damping the bond its
    /// dashpots. `ivdep` rather than `omp simd`:
    /// OpenMP's lowering, which comes before inlining, would keep every local that a call takes
    /// by reference in memory lane by lane, and GCC 12 then does not vectorise the loop. The
    /// lanes of pairs apart and of broken bonds are computed and then discarded by selects (never
    /// multiplied by 0), so that a 0/0 there stays out of the results; this needs IEEE
    /// arithmetic (no -ffast-math). A law whose force calls a libm function (std::pow) would keep
    /// the loop scalar: Hooke's fifth root is Newton's iteration for that reason.
    template <bool with_rolling, bool with_damping, class Law>
    void
    bond_law(BondLanes<Law> &lanes, const Law &law, BondStore &bonds, const std::size_t begin,
             const std::size_t n, const ParallelBondParameters &parameters, const double dt)
    {
      const double        *inverse_length  = bonds.inverse_length.data() + begin;
      double              *shear_force     = bonds.shear_force_on_second[begin].data();
      double              *twisting_moment = bonds.twisting_moment.data() + begin;
      double              *bending_moment  = bonds.bending_moment_on_second[begin].data();
      double              *contact_history = bonds.contact_history[begin].data();
      const ParallelBondParameters &material = bonds.parameters();
      const double tensile_strength = parameters.tensile_strength;
      const double shear_strength   = parameters.shear_strength;
      const bool   absolute_normal_force = parameters.absolute_normal_force;
      const double damping_ratio    = parameters.damping_ratio;
#pragma GCC ivdep
      for (std::size_t k = 0; k < n; ++k)
        {
          const LaneVec3 separation = lane(lanes.separation, k);
          const double   distance   = separation.norm();
          const LaneVec3 normal     = separation * (1.0 / distance);
          const double   radius_i   = lanes.radius_i[k];
          const double   radius_j   = lanes.radius_j[k];
          const LaneVec3 spin_i     = lane(lanes.spin_i, k);
          const LaneVec3 spin_j     = lane(lanes.spin_j, k);
          const LaneVec3 velocity_difference = lane(lanes.velocity_difference, k);

          // The pair's contact (physics.md section 2), zero unless the two overlap.
          const double   overlap  = radius_i + radius_j - distance;
          const bool     touching = overlap > 0.0;
          const typename Law::Coefficients c = lanes.lane_coefficients(k);
          LaneVec3 history = interleaved(contact_history, k);
          LaneVec3 contact_force_on_i, torque_on_i, torque_on_j;
          pair_contact_load(law, c, radius_i, radius_j, lanes.inverse_mass_i[k],
                            lanes.inverse_mass_j[k],
                            normal, touching ? overlap : 0.0, velocity_difference, spin_i, spin_j,
                            with_rolling, dt, history, contact_force_on_i, torque_on_i,
                            torque_on_j);
          set_interleaved(contact_history, k, zero_unless(touching, history));
          contact_force_on_i = zero_unless(touching, contact_force_on_i);
          torque_on_i        = zero_unless(touching, torque_on_i);
          torque_on_j        = zero_unless(touching, torque_on_j);

          // The bond, from the relative motion of this step at its centre.
          const bool     intact = lanes.state[k] == static_cast<std::int64_t>(BondState::intact);
          // The bond's centre lies at a_i n from i's centre and at a_j n from j's (a_j < 0).
          const double   arm_i  = centre_distance(radius_i, radius_j, distance);
          const double   arm_j  = arm_i - distance;
          const LaneVec3 motion_of_j =
            (velocity_difference + LaneVec3(arm_j * spin_j - arm_i * spin_i).cross(normal)) * dt;
          const LaneVec3 rotation_of_j = (spin_j - spin_i) * dt;

          // kb_n I = kb_n A Rb^2 / 4 and kb_s J = kb_s A Rb^2 / 2 (A = pi Rb^2, I = pi Rb^4 / 4,
          // J = pi Rb^4 / 2; physics.md section 3).
          const BondStiffness stiffness =
            bond_stiffness(material, radius_i, radius_j, inverse_length[k]);
          const double rb_squared   = stiffness.radius * stiffness.radius;
          const double axial        = stiffness.axial;
          const double shear_k      = stiffness.shear;
          const double normal_force = stiffness.normal_force(distance);
          const double twist_angle  = rotation_of_j.dot(normal);
          const LaneVec3 shear = rotate_into_plane(interleaved(shear_force, k), normal) -
                                 shear_k * tangential_part(motion_of_j, normal);
          const LaneVec3 bending =
            rotate_into_plane(interleaved(bending_moment, k), normal) -
            (0.25 * axial * rb_squared) * (rotation_of_j - twist_angle * normal);
          const double twist = twisting_moment[k] - (0.5 * shear_k * rb_squared) * twist_angle;
          // A broken bond carries nothing: its state is zeroed (a store whatever the state, so
          // that the loop needs no masked stores).
          const LaneVec3 shear_on_j = zero_unless(intact, shear);
          const LaneVec3 bending_on_j = zero_unless(intact, bending);
          const double   twist_on_j   = intact ? twist : 0.0;
          set_interleaved(shear_force, k, shear_on_j);
          set_interleaved(bending_moment, k, bending_on_j);
          twisting_moment[k] = twist_on_j;

          LaneVec3 moment_on_j  = twist_on_j * normal + bending_on_j;
          LaneVec3 lateral_on_j = shear_on_j;
          LaneVec3 force_on_j   = shear_on_j - (intact ? normal_force : 0.0) * normal;
          if constexpr (with_damping)
            {
              // The bond's dashpots (ParallelBondParameters::damping_ratio): against the relative
              // velocity and spin at its centre, each 2 zeta sqrt(k m*) of its spring k, with the
              // pair's reduced mass m* (I* for the moments, I = 0.4 m R^2). They stay out of the
              // failure loads.
              const double reduced_mass = 1.0 / (lanes.inverse_mass_i[k] + lanes.inverse_mass_j[k]);
              const double reduced_inertia = 0.4 / (lanes.inverse_mass_i[k] / (radius_i * radius_i) +
                                                    lanes.inverse_mass_j[k] / (radius_j * radius_j));
              const double   twice_zeta    = intact ? 2.0 * damping_ratio : 0.0;
              const LaneVec3 velocity_of_j = motion_of_j * (1.0 / dt);
              const LaneVec3 spin_of_j     = rotation_of_j * (1.0 / dt);
              const double   normal_speed  = velocity_of_j.dot(normal);
              const double   twist_speed   = spin_of_j.dot(normal);
              const LaneVec3 damping_shear =
                (twice_zeta * std::sqrt(shear_k * reduced_mass)) * (normal_speed * normal - velocity_of_j);
              const double damping_normal = -twice_zeta * std::sqrt(axial * reduced_mass) * normal_speed;
              moment_on_j =
                moment_on_j +
                (twice_zeta * std::sqrt(0.25 * axial * rb_squared * reduced_inertia)) * (twist_speed * normal - spin_of_j) -
                (twice_zeta * std::sqrt(0.5 * shear_k * rb_squared * reduced_inertia) * twist_speed) * normal;
              lateral_on_j = lateral_on_j + damping_shear;
              force_on_j   = force_on_j + damping_shear + damping_normal * normal;
            }
          set_lane(lanes.force_on_j, k, force_on_j - contact_force_on_i);
          const LaneVec3 normal_cross_shear = normal.cross(lateral_on_j);
          set_lane(lanes.torque_on_i, k, torque_on_i - arm_i * normal_cross_shear - moment_on_j);
          set_lane(lanes.torque_on_j, k, torque_on_j + arm_j * normal_cross_shear + moment_on_j);

          lanes.failure[k] =
            intact ? failure_state(normal_force, shear, twist, bending, stiffness.radius,
                                   tensile_strength, shear_strength, absolute_normal_force)
                   : static_cast<std::int64_t>(BondState::intact);
        }
    }

    /// Adds the loads of the lanes to the particles. The bonds come sorted by first particle, so
    /// the loads on a first particle are summed over its run of bonds and added once.
    template <class Law>
    void
    add_loads(const BondLanes<Law> &lanes, const BondStore &bonds, const std::size_t begin,
              const std::size_t n, ParticleStore &p)
    {
      std::uint32_t run_particle = bonds.first[begin];
      Vec3          run_force    = Vec3::Zero();
      Vec3          run_torque   = Vec3::Zero();
      for (std::size_t k = 0; k < n; ++k)
        {
          const std::uint32_t i = bonds.first[begin + k];
          const std::uint32_t j = bonds.second[begin + k];
          if (i != run_particle)
            {
              p.force[run_particle] += run_force;
              p.torque[run_particle] += run_torque;
              run_force.setZero();
              run_torque.setZero();
              run_particle = i;
            }
          const Vec3 force_on_j = vec3(lanes.force_on_j, k);
          p.force[j] += force_on_j;
          p.torque[j] += vec3(lanes.torque_on_j, k);
          run_force -= force_on_j;
          run_torque += vec3(lanes.torque_on_i, k);
        }
      p.force[run_particle] += run_force;
      p.torque[run_particle] += run_torque;
    }
  } // namespace

  template <class Law>
  void
  ParallelBondModel::apply(BondStore &bonds, const std::size_t begin, const std::size_t end,
                           ParticleStore &p, const LawTable<Law> &contact, const double dt,
                           const double time, std::vector<BrokenBond> &broken) const
  {
    const bool     with_rolling = contact.has_rolling_friction();
    const bool     with_damping = parameters_.damping_ratio > 0.0;
    BondLanes<Law> lanes;
    // The law compiled for each case, so that undamped bonds pay nothing for the dashpots.
    const auto law_over_block = [&](auto rolling, const std::size_t n, const std::size_t block_begin) {
      if (with_damping)
        bond_law<decltype(rolling)::value, true>(lanes, contact.law, bonds, block_begin, n, parameters_, dt);
      else
        bond_law<decltype(rolling)::value, false>(lanes, contact.law, bonds, block_begin, n, parameters_, dt);
    };
    if (contact.n_columns == 1)
      lanes.fill_coefficients(contact);
    for (std::size_t block_begin = begin; block_begin < end; block_begin += block_size)
      {
        const std::size_t n = std::min(block_size, end - block_begin);
        lanes.gather(bonds, block_begin, n, p, contact);
        if (with_rolling)
          law_over_block(std::true_type{}, n, block_begin);
        else
          law_over_block(std::false_type{}, n, block_begin);
        add_loads(lanes, bonds, block_begin, n, p);
        for (std::size_t k = 0; k < n; ++k)
          if (lanes.failure[k] != static_cast<std::int64_t>(BondState::intact))
            record_failure(bonds, block_begin + k, static_cast<BondState>(lanes.failure[k]), p, time,
                           broken);
      }
  }

  namespace
  {
    /// The addresses of apply() for every law of ContactLaw: kept (`used`) although nothing
    /// reads them, so that this file compiles apply() for each law.
    template <class... Laws>
    constexpr auto
    apply_for_every_law(std::variant<Laws...> *)
    {
      return std::make_tuple(&ParallelBondModel::apply<Laws>...);
    }
    [[gnu::used]] const auto apply_instances =
      apply_for_every_law(static_cast<ContactLaw *>(nullptr));
  } // namespace

  void
  ParallelBondModel::record_failure(BondStore &bonds, const std::size_t b, const BondState mode,
                                    ParticleStore &p, const double time,
                                    std::vector<BrokenBond> &broken)
  {
    const std::uint32_t i = bonds.first[b];
    const std::uint32_t j = bonds.second[b];
    const Vec3   separation = p.position[j] - p.position[i];
    const double distance   = separation.norm();
    const Vec3   centre =
      p.position[i] + centre_distance(p.radius[i], p.radius[j], distance) / distance * separation;
    bonds.state[b] = mode;
    broken.push_back({p.id[i], p.id[j], time, centre, mode});
    ++p.n_broken_bonds[i];
    ++p.n_broken_bonds[j];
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
    require_in_range("bond/damping_ratio", damping_ratio, "", 0.0, Bound::closed, 1.0, Bound::closed);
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
    const BondStiffness k = bonds.stiffness(b, particles);
    const double rb_squared = k.radius * k.radius;
    const double normal_force = k.normal_force(
      (particles.position[bonds.second[b]] - particles.position[bonds.first[b]]).norm());
    return normal_force * normal_force / (2.0 * k.axial) +
           bonds.shear_force_on_second[b].squaredNorm() / (2.0 * k.shear) +
           bonds.twisting_moment[b] * bonds.twisting_moment[b] / (k.shear * rb_squared) +
           bonds.bending_moment_on_second[b].squaredNorm() / (0.5 * k.axial * rb_squared);
  }

  void
  BondStore::add(std::uint32_t a, std::uint32_t b, const ParticleStore &particles,
                 const ParallelBondParameters &parameters)
  {
    if (a == b)
      throw InputError("a bond needs two different particles (slot " + std::to_string(a) + ")");
    if (empty())
      parameters_ = parameters;
    else if (parameters.youngs_modulus != parameters_.youngs_modulus ||
             parameters.poisson_ratio != parameters_.poisson_ratio ||
             parameters.radius_ratio != parameters_.radius_ratio)
      throw std::logic_error("BondStore::add(): the bonds of a store share one bond material");
    if (a > b)
      std::swap(a, b);
    first.push_back(a);
    second.push_back(b);
    inverse_length.push_back(1.0 / (particles.position[b] - particles.position[a]).norm());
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
           (inverse_length.capacity() + twisting_moment.capacity()) * sizeof(double) +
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
    permute(inverse_length, kept);
    permute(twisting_moment, kept);
    permute(shear_force_on_second, kept);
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
    archive(inverse_length);
    archive(twisting_moment);
    archive(shear_force_on_second);
    archive(bending_moment_on_second);
    archive(contact_history);
    archive(state);
  }
} // namespace floe::dem
