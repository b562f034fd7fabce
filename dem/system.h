#pragma once
// The DEM system: particles, their bonds, the contact search, walls and water, advanced in time
// by velocity Verlet (physics.md sections 1–6). It is the one object a scene builds and a
// coupling drives: set it up with the models the scene asks for (and only those), call
// initialize() once, then step(). Models a scene leaves out cost nothing: no bond loop without
// bonds, no wall search without walls, no water forces in a dry scene.
//
// One step:  half kick and drift (and the rebuild check)  ->  rebuild if needed (drop escaped
// particles, sort, new neighbour list, wall candidates)  ->  forces (body forces, water, pair
// contacts and bonds in colour-ordered slabs, walls)  ->  second half kick.
//
// A restart: build the scene again as for the first run, call initialize(), then load_state()
// with what save_state() wrote; the run goes on as if never interrupted.
#include "dem/bond/parallel_bond.h"
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/search/neighbour_list.h"
#include "dem/time_step.h"
#include "dem/wall/wall.h"
#include "dem/water/water.h"

#include <array>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <optional>
#include <vector>

namespace floe::dem
{
  class StateArchive;

  /// The six faces of a DomainBox, in the order of the counts System keeps.
  enum class BoxFace : std::size_t { lower_x, upper_x, lower_y, upper_y, lower_z, upper_z };
  inline constexpr std::size_t n_box_faces = 6;

  /// An axis-aligned box; particles whose centre leaves it are dropped and counted by the face
  /// they left through, so that a scene can tell rubble cleared downstream from ice flung out.
  /// Downstream (+x) the box may end sooner beside a channel along x: centres past
  /// beside_upper_x farther than channel_half_width from y = channel_centre_y are outside too,
  /// leaving through upper_x, so that ice passing beside a structure can be cleared before the
  /// rubble of the channel it cuts. With beside_upper_x infinite (the default) it is the box alone.
  struct DomainBox
  {
    Vec3   lower; ///< [m]
    Vec3   upper; ///< [m]
    double beside_upper_x     = std::numeric_limits<double>::infinity(); ///< [m]
    double channel_centre_y   = 0.0;                                      ///< [m]
    double channel_half_width = std::numeric_limits<double>::infinity(); ///< [m], > 0
    bool   contains(const Vec3 &x) const
    {
      return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all() && !beside_channel_past_end(x);
    }
    /// The face a centre outside the box has left through: the one it lies farthest beyond, or
    /// upper_x for a centre inside the box but past the end beside the channel.
    BoxFace face_left(const Vec3 &x) const;

  private:
    bool beside_channel_past_end(const Vec3 &x) const
    {
      return x.x() > beside_upper_x && std::abs(x.y() - channel_centre_y) > channel_half_width;
    }
  };

  /// A particle as the domain dropped it: its permanent id, the time, where it was and how it
  /// moved (the last state it had in the system).
  struct DroppedParticle
  {
    std::uint32_t id       = 0;
    double        time     = 0.0;          ///< [s]
    Vec3          position = Vec3::Zero(); ///< [m]
    Vec3          velocity = Vec3::Zero(); ///< [m/s]
  };

  /// A pair System::add_particles() was asked to bond and did not, for output: where the inflow
  /// could not join a fed row to the ice.
  struct RefusedBond
  {
    std::uint32_t particle_id_a = 0; ///< permanent ids of the two particles
    std::uint32_t particle_id_b = 0;
    double        time          = 0.0; ///< [s]
    /// The pair's midpoint, or the position of the one particle in the system where the other
    /// is not (left out, or gone); NaN where neither is [m].
    Vec3   position   = Vec3::Zero();
    /// distance / (R_a + R_b) - 1: positive apart, negative overlapping; NaN where a particle
    /// is not in the system [-].
    double gap_strain = 0.0;
  };

  /// Scene-level settings of the integration (SI units).
  struct SystemParameters
  {
    Vec3   gravity          = Vec3(0.0, 0.0, -9.81); ///< g [m/s^2]
    double time_step        = 0.0;  ///< dt [s]; 0: time_step_fraction of the stable bound
    double time_step_fraction = default_step_fraction; ///< of the bound, in (0, 1], where time_step is 0 [-]
    /// How the messages name the two above (a scene's own keys).
    std::string time_step_name = "time_step", time_step_fraction_name = "time_step_fraction";
    double skin             = 0.0;  ///< Verlet-list skin [m]; 0 picks 0.1 x the mean diameter
    double max_impact_speed = 1.0;  ///< for the Hertz time-step limit [m/s]
    /// Cundall's local damping alpha in [0, 1) [-]: each component of a free particle's force
    /// (and torque) is reduced by alpha |F| in the direction of its velocity. For quasi-static
    /// runs (bending tests, relaxation) only; 0, the default, leaves the dynamics untouched.
    double local_damping    = 0.0;
    std::optional<DomainBox> domain; ///< none: particles are never dropped

    void check() const;
  };

  /// Energies of the system [J].
  struct Energy
  {
    double translational = 0.0; ///< sum 1/2 m v^2
    double rotational    = 0.0; ///< sum 1/2 I w^2
    double bond          = 0.0; ///< bond strain energy
    /// normal elastic energy of the contacts, by the scene's law (Hertz: (8/15) Y* sqrt(R*)
    /// d^(5/2), Hooke: k_n d^2 / 2)
    double contact       = 0.0;
    double total() const { return translational + rotational + bond + contact; }
  };

  /// A bond to form, by the permanent ids of its two particles.
  using BondedPair = std::array<std::uint32_t, 2>;

  /// A pair named for a bond by System::add_particles() is bonded only where its two spheres
  /// overlap by no more than this fraction of the sum of their radii [-] (apart: see
  /// named_bond_gap_limit); a fed particle overlapping a sphere by more is not put in. An intact
  /// sheet's bonds are strained far less (their failure strain sigma_max / E is about 1e-5 in
  /// the study's ice). A pair far off is no longer the lattice's pair: its row has broken up; a
  /// bond formed unstrained across that distance would be a lever of its length, its rotational
  /// mode stiffer than any of the lattice's by the ratio of the lengths, past the step's bound.
  constexpr double named_bond_strain_limit = 0.01;

  /// A named pair whose spheres are apart (not overlapping) is bonded up to this fraction of the
  /// sum of their radii [-]: a crack that has run to the inflow's boundary holds its sides a
  /// little apart (1.1 to 2.4 % in the walled 2 m window at 0.14 m/s, one pair of each fed row);
  /// refusing the pairs across it cut the crack into every fed row, whatever its loads. Fed ice
  /// is intact: a crack runs on into it only by breaking its bonds (in the soft cone's window,
  /// rows bonded across a crack opening under tension broke again within 0.05 s). A bond 5 %
  /// longer is 5 % stiffer on its lever, its mode about 2.5 % higher, inside the step's margin
  /// (the levers that made a window unstable were 5 to 87 cm, across a broken-up back).
  constexpr double named_bond_gap_limit = 0.05;

  class System
  {
  public:
    /// Below this many particles a loop runs on one thread: waking threads would cost more.
    static constexpr std::int64_t min_particles_for_threads = 4096;

    System(ParticleStore particles, MaterialTable materials, const SystemParameters &parameters);

    /// Bonds every pair whose gap is below the model's formation gap (set-up, before initialize()).
    void add_bonds(const ParallelBondParameters &parameters);
    void add_wall(Wall wall);
    void set_water(const WaterParameters &water);
    /// The speed [m/s] along +x of the plates behind the particles driven by a plate
    /// (Motion::plate); 0 until set.
    void   set_plate_speed(double speed) { plate_speed_ = speed; }
    double plate_speed() const { return plate_speed_; }

    /// A constant point load [N] on the particle with permanent id @p particle_id (until the
    /// particle is dropped); loads on the same particle add up.
    void add_point_load(std::uint32_t particle_id, const Vec3 &load);

    /// The current slot of the particle with permanent id @p particle_id, or invalid_slot.
    std::uint32_t slot_of(std::uint32_t particle_id) const;
    /// Checks the scene, fixes the time step (refusing an unsafe one), builds the search and
    /// computes the first forces. Throws InputError for a scene that cannot run.
    void initialize();

    /// Adds @p batch's particles to the running scene (an inflow boundary), with new permanent
    /// ids (next_id() onwards, in the batch's order), and forms the bonds @p pairs (permanent
    /// ids, old or new), each unstrained at the pair's present distance. The pairs are named
    /// rather than found by the formation gap: a running sheet is strained, and a gap of its
    /// strain would leave bonds out. A pair with a particle no longer in the system, or whose
    /// spheres overlap by more than named_bond_strain_limit or are apart by more than
    /// named_bond_gap_limit of the sum of their radii, is refused (counted by
    /// n_bonds_refused(), listed by refused_bonds()). Their forces count from the next step. After initialize(); they
    /// must be of the scene's materials, and of a size the scene's time step allows (the step is
    /// not checked again). A particle of the batch whose place is taken (a sphere
    /// there overlaps it by more than named_bond_strain_limit of the two radii) would, put in,
    /// fling both apart by the overlap's contact (a fed row at the flexible cone's window back,
    /// put 6 % of the radii into a piece the centre-line crack had let in, broke the back up).
    /// Where a sphere of the sheet takes the place, the batch's particle is left out, its id
    /// used up, its pairs refused (counted by n_particles_left_out()). Where only spheres of
    /// loose pieces take it (pieces, joined by intact bonds, of fewer particles than the batch, a
    /// row of the sheet's width in every layer: rubble at the boundary, where the intact ice
    /// enters), the batch's particle replaces those spheres: they leave the system (counted by
    /// n_particles_replaced()), and a bond of theirs to the rest of their piece goes with them,
    /// not counted as broken. Leaving it out instead left a hole that the next rows, unbonded
    /// round it, widened (the same back, a two-particle piece in the place of four fed ones:
    /// 144 fed particles left out in the next 0.6 s).
    void add_particles(const ParticleStore &batch, const std::vector<BondedPair> &pairs);

    /// Advances one time step. Throws InstabilityError (step, time, bound) when the state turns
    /// non-finite.
    void step();

    const ParticleStore &particles() const { return particles_; }
    ParticleStore       &particles() { return particles_; }
    const BondStore     &bonds() const { return bonds_; }
    const std::vector<BrokenBond> &broken_bonds() const { return broken_bonds_; }
    const std::vector<Wall> &walls() const { return walls_; }
    std::vector<Wall>       &walls() { return walls_; }
    const MaterialTable &materials() const { return materials_; }
    const TimeStepLimits &time_step_limits() const { return limits_; }
    const NeighbourList  &neighbour_list() const { return neighbours_; }

    double        time_step() const { return dt_; }
    double        time() const { return time_; }
    std::uint64_t n_steps() const { return n_steps_; }
    /// The particles advanced, summed over the steps: a run's work, whose particle count may
    /// change (an inflow feeds, rubble leaves).
    std::uint64_t n_particle_steps() const { return n_particle_steps_; }
    /// Particles dropped on leaving the domain, in all and through one face.
    std::size_t   n_dropped_particles() const;
    std::size_t   n_dropped_through(const BoxFace face) const { return n_dropped_[static_cast<std::size_t>(face)]; }
    /// The last particle dropped through @p face by this process (a checkpoint does not keep it:
    /// it is for the messages that say where ice is lost), if any.
    const std::optional<DroppedParticle> &last_dropped_through(const BoxFace face) const
    {
      return last_dropped_[static_cast<std::size_t>(face)];
    }
    std::size_t   n_rebuilds() const { return n_rebuilds_; }
    std::size_t   n_bonds_initial() const { return n_bonds_initial_; }
    std::size_t   n_particles_added() const { return n_added_; }       ///< by add_particles(), left out or not
    /// Particles add_particles() left out, their place taken.
    std::size_t   n_particles_left_out() const { return n_left_out_; }
    /// Particles of loose pieces add_particles() replaced by the batch's particle in their place.
    std::size_t   n_particles_replaced() const { return n_replaced_; }
    std::size_t   n_bonds_added() const { return n_bonds_added_; }     ///< by add_particles()
    /// Pairs add_particles() was asked to bond and did not: a particle gone, or not touching.
    std::size_t   n_bonds_refused() const { return refused_bonds_.size(); }
    /// Those pairs, in the order they were refused.
    const std::vector<RefusedBond> &refused_bonds() const { return refused_bonds_; }
    bool          has_bonds() const { return bond_model_.has_value(); }

    Energy energy() const;
    /// Heap bytes of particles, bonds and the neighbour list.
    std::size_t memory_bytes() const;

    /// Writes everything that evolves (time, counters, particles, bonds, broken bonds and refused pairs, the
    /// neighbour list and what decides its next rebuild, point loads, walls) to @p out, in the
    /// binary format of dem/checkpoint.h. After initialize().
    void save_state(std::ostream &out) const;

    /// Restores a state written by save_state() into this system, built from the same scene and
    /// initialize()d. A checkpoint of another scene (number of particles, bonds formed,
    /// materials, contact law, walls and their kinds, mesh vertices or triangles, time step, skin) throws
    /// InputError saying what differs, before anything changes; so does a damaged one, after
    /// which the system is unusable.
    void load_state(std::istream &in);

  private:
    void archive_state(StateArchive &archive);
    void archive_scene(StateArchive &archive);
    void kick_and_drift();
    /// Throws InstabilityError naming the step, the first non-finite particle (where it was, its
    /// bonds) and the time-step bounds.
    [[noreturn]] void throw_instability(std::int64_t n_non_finite) const;
    /// Where the system's particles overlap the places of @p batch's by more than
    /// named_bond_strain_limit of the two radii (add_particles()).
    struct PlacesTaken
    {
      std::vector<bool> by_sheet; ///< per batch particle: a particle of the sheet overlaps it (left out)
      std::vector<bool> replaced; ///< per system particle: of a loose piece, in the place of one put in
    };
    PlacesTaken places_taken(const ParticleStore &batch) const;
    void kick();
    bool needs_rebuild() const;
    /// @p drop: per slot, particles to take out besides those that left the domain.
    void rebuild(const std::vector<bool> &drop = {});
    void compute_forces();
    void add_body_forces();
    void apply_local_damping();
    void add_pair_and_bond_forces();
    template <class Law>
    void add_slab_forces(const SlotRange &slab, const LawTable<Law> &contact,
                         std::vector<BrokenBond> &newly_broken);
    /// Records the pair (permanent ids @p id_a, @p id_b; slots @p i, @p j, one or both
    /// invalid_slot) as refused, a particle not in the system.
    void refuse_missing_pair(std::uint32_t id_a, std::uint32_t id_b, std::uint32_t i, std::uint32_t j);
    /// Bonds the touching pairs of the neighbour list (at set-up).
    void form_bonds();

    ParticleStore                    particles_;
    MaterialTable                    materials_;
    SystemParameters                 parameters_;
    BondStore                        bonds_;
    std::optional<ParallelBondModel> bond_model_;
    std::vector<BrokenBond>          broken_bonds_;
    std::vector<std::vector<BrokenBond>> broken_per_slab_;
    std::vector<RefusedBond>         refused_bonds_;
    NeighbourList                    neighbours_;
    std::vector<Wall>                walls_;
    std::optional<WaterParameters>   water_;
    TimeStepLimits                   limits_;
    std::vector<Vec3>                position_at_build_;
    std::vector<std::uint32_t>       slot_of_id_;
    std::vector<std::pair<std::uint32_t, Vec3>> point_loads_; ///< (particle id, load [N])

    double        dt_   = 0.0;
    double        skin_ = 0.0;
    double        time_ = 0.0;
    double        max_displacement_squared_ = 0.0;
    double        plate_speed_ = 0.0;
    std::uint64_t n_steps_   = 0;
    std::uint64_t n_particle_steps_ = 0;
    std::array<std::size_t, n_box_faces> n_dropped_{}; ///< by BoxFace
    std::array<std::optional<DroppedParticle>, n_box_faces> last_dropped_{}; ///< by BoxFace

    std::size_t   n_rebuilds_ = 0;
    std::size_t   n_bonds_initial_ = 0;
    std::size_t   n_added_ = 0;
    std::size_t   n_bonds_added_ = 0;
    std::size_t   n_left_out_ = 0;
    std::size_t   n_replaced_ = 0;
    bool          initialized_ = false;
  };
} // namespace floe::dem
