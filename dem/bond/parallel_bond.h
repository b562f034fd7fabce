#pragma once
// Potyondy–Cundall parallel bonds (physics.md section 3), stored once per pair in flat arrays.
// A bond is a cylinder of radius Rb = lambda min(R_i, R_j) between two particle centres; it
// carries a normal force (from the change of centre distance), a shear force, a twisting and a
// bending moment (updated incrementally from the relative motion of one step and rotated with the
// bond axis), and breaks for good when tension + bending or shear + twist reaches its strength.
// The contact of a bonded pair (the scene's contact law), active while the two overlap, is
// evaluated here too, so that bonded pairs stay out of the contact search. A broken bond keeps only that contact (from
// the step after it broke, its shear force and moments are zero) until the next neighbour-list
// rebuild, when the pair passes to the contact search with its history. The law runs on blocks
// of bonds, one bond per SIMD lane (parallel_bond.cc): gather the two particles of each, apply
// the law to the whole block in one vectorised loop, then add the loads to the particles.
#include "dem/contact/pair_history.h"
#include "dem/contact/contact_law.h"
#include "dem/particles.h"
#include "dem/vector.h"

#include <cstdint>
#include <vector>

namespace floe::dem
{
  class StateArchive;

  /// The bond model of a scene: the bond material and its strengths (SI units).
  struct ParallelBondParameters
  {
    double youngs_modulus   = 1.0e8;  ///< E of the bond [Pa]; kb_n = E / L
    double poisson_ratio    = 0.3;    ///< nu [-]; kb_s = E / (2 (1 + nu) L)
    double radius_ratio     = 1.0;    ///< lambda [-]: Rb = lambda min(R_i, R_j)
    double tensile_strength = 33.0e3; ///< sigma_max [Pa]
    double shear_strength   = 33.0e3; ///< tau_max [Pa]
    double formation_gap    = 1.0e-6; ///< bonds form where the gap is below this times (R_i + R_j) [-]
    /// The normal force in the tensile criterion sigma = F_n / A + |M_b| Rb / I (physics.md 3):
    /// false, F_n signed (Potyondy & Cundall 2004: compression lowers sigma, a bond in pure
    /// compression never breaks in tension); true, |F_n| (the study's Eq. 8: compression counts
    /// as tension does).
    bool   absolute_normal_force = false;
    /// zeta [-]: a dashpot beside each of the bond's four springs (normal, shear, bending,
    /// twist), 2 zeta sqrt(k m*) for a spring k between reduced mass (or inertia) m*, as a
    /// viscoelastic bond (LAMMPS's bpm/rotational damps the same four motions). 0: the elastic
    /// bond of Potyondy & Cundall. It acts on the relative motion only, not on a drift or a
    /// rigid rotation, and the failure criterion sees the springs' loads alone.
    double damping_ratio = 0.0;

    /// Whether two spheres of radii summing to @p sum_radii [m], centres @p distance [m] apart,
    /// are close enough to bond (the gap below formation_gap of the sum).
    bool touches(const double distance, const double sum_radii) const
    {
      return distance - sum_radii < formation_gap * sum_radii;
    }
    void check() const;
  };

  /// How a bond failed.
  enum class BondState : std::uint8_t
  {
    intact        = 0,
    broken_tension = 1, ///< tension + bending reached sigma_max
    broken_shear   = 2, ///< shear + twist reached tau_max
  };

  /// Where and when a bond broke, for output.
  struct BrokenBond
  {
    std::uint32_t particle_id_a; ///< permanent ids of the two particles
    std::uint32_t particle_id_b;
    double        time;     ///< [s]
    Vec3          position; ///< the bond centre at failure [m]
    BondState     mode;
  };

  /// A bond's cross-section and stiffnesses (physics.md section 3).
  struct BondStiffness
  {
    double radius;         ///< Rb = lambda min(R_i, R_j) [m]
    double youngs_area;    ///< E A = E pi Rb^2 [N]
    double inverse_length; ///< 1/L [1/m]
    double axial;          ///< kb_n A = E A / L [N/m]
    double shear;          ///< kb_s A = G A / L, G = E / (2 (1 + nu)) [N/m]

    /// F_n = kb_n A (d - L) = E A (d / L - 1) at centre distance @p distance [m]; tension > 0 [N].
    double normal_force(const double distance) const
    {
      return youngs_area * (distance * inverse_length - 1.0);
    }
  };

  /// The stiffnesses of a bond of @p parameters between spheres of radii @p radius_i and
  /// @p radius_j [m] formed at centre distance 1 / @p inverse_length.
  inline BondStiffness
  bond_stiffness(const ParallelBondParameters &parameters, const double radius_i,
                 const double radius_j, const double inverse_length)
  {
    const double rb          = parameters.radius_ratio * (radius_i < radius_j ? radius_i : radius_j);
    const double youngs_area = pi * parameters.youngs_modulus * rb * rb;
    const double axial       = youngs_area * inverse_length;
    return {rb, youngs_area, inverse_length, axial,
            axial * (0.5 / (1.0 + parameters.poisson_ratio))};
  }

  /// The bonds of a scene. Slot indices refer to the ParticleStore; first[k] < second[k] always.
  /// Per bond it keeps what changes (the loads, the pair's contact history, the state) and the
  /// length at formation; the radius and stiffnesses derive from the particles' radii and the
  /// store's one bond material (bond_stiffness()): the bond kernel computes them faster than it
  /// would read them (24 bytes more per bond and step).
  class BondStore
  {
  public:
    std::size_t size() const { return first.size(); }
    bool        empty() const { return first.empty(); }

    /// Adds a bond between slots a and b (any order) with the current centre distance as L. All
    /// bonds of a store share one bond material: @p parameters must be those of the first bond.
    void add(std::uint32_t a, std::uint32_t b, const ParticleStore &particles,
             const ParallelBondParameters &parameters);

    /// The bond material of the store (that of its first bond).
    const ParallelBondParameters &parameters() const { return parameters_; }
    /// Bond @p b's radius and stiffnesses.
    BondStiffness
    stiffness(const std::size_t b, const ParticleStore &particles) const
    {
      return bond_stiffness(parameters_, particles.radius[first[b]], particles.radius[second[b]],
                            inverse_length[b]);
    }

    std::size_t n_intact() const;
    std::size_t memory_bytes() const;

    /// Follows a reordering of the particles (old_to_new[old] = new slot, or invalid_slot when the
    /// particle was dropped: its bonds go too). Keeps first < second (flipping the state's signs
    /// where the order of a pair changes) and sorts the bonds by first slot.
    void remap(const std::vector<std::uint32_t> &old_to_new);

    /// Removes the broken bonds, returning their pairs' contact histories for the contact search.
    std::vector<PairHistory> remove_broken();

    /// Writes every array to, or reads it from, a checkpoint (dem/checkpoint.h).
    void archive_state(StateArchive &archive);

    // Per bond, structure of arrays.
    std::vector<std::uint32_t> first, second;         ///< particle slots, first < second
    std::vector<double>        inverse_length;        ///< 1/L, L the centre distance at formation [1/m]
    std::vector<Vec3>          shear_force_on_second;    ///< F_s, acting on `second` [N]
    std::vector<double>        twisting_moment;          ///< M_t about the axis first->second, on `second` [N m]
    std::vector<Vec3>          bending_moment_on_second; ///< M_b, on `second` [N m]
    std::vector<Vec3>          contact_history;          ///< delta_t of the pair's contact [m]
    std::vector<BondState>     state;

  private:
    /// Keeps bonds kept[0], kept[1], ... in that order and drops the others.
    void keep_only(const std::vector<std::uint32_t> &kept);

    ParallelBondParameters parameters_;
  };

  /// The bond law of physics.md section 3 applied to a range of bonds per call; the parameters
  /// are checked once and the stiffnesses per area derived once, at set-up.
  class ParallelBondModel
  {
  public:
    explicit ParallelBondModel(const ParallelBondParameters &parameters);

    const ParallelBondParameters &parameters() const { return parameters_; }

    /// Bond strain energy of bond @p b: F_n^2/(2 k_n A) + |F_s|^2/(2 k_s A) + M_t^2/(2 k_s J)
    /// + |M_b|^2/(2 k_n I) [J].
    double strain_energy(const BondStore &bonds, std::size_t b, const ParticleStore &particles) const;

    /// Forces and moments of the intact bonds among [@p begin, @p end), added to both particles
    /// of each; the contact of every pair of the range where the two overlap (the law and the
    /// coefficients of the particle materials' pairs in @p contact). The bonds that break in
    /// this step are marked and appended to @p broken. Compiled for every law of ContactLaw.
    template <class Law>
    void apply(BondStore &bonds, std::size_t begin, std::size_t end, ParticleStore &particles,
               const LawTable<Law> &contact, double dt, double time,
               std::vector<BrokenBond> &broken) const;

  private:
    /// Marks bond @p b broken in @p mode and appends where and when to @p broken.
    static void record_failure(BondStore &bonds, std::size_t b, BondState mode,
                               ParticleStore &particles, double time,
                               std::vector<BrokenBond> &broken);

    ParallelBondParameters parameters_;
  };
} // namespace floe::dem
