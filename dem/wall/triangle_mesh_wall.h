#pragma once
// The structure's wetted surface as a wall of triangles (physics.md section 5): the cone of the
// study (about 12,000 triangles), or any surface read from an STL file. A particle touches the
// nearest point of a triangle, which lies in its face, on one of its edges or at one of its
// vertices; the normal runs from the particle centre to that point and the overlap is R minus
// the distance, so the mesh is two-sided and need not be closed. Each contact is the
// scene's contact law (section 2) with R* = R_i, m* = m_i, and the mesh's velocity at the contact
// point (interpolated from its vertices) in the relative velocity.
//
// One physical contact is counted once where triangles share an edge or a vertex. A contact on a
// feature (face, edge, vertex) is genuine when its point is a local minimum of the distance over
// the whole surface: for an edge or a vertex, when every triangle that shares it finds its own
// nearest point there (a triangle's distance is convex, so its nearest point is its only local
// minimum). Hence: face contacts are kept; an edge or vertex contact is kept once, on its
// lowest-numbered triangle, when all triangles sharing the feature report it, and dropped
// otherwise (for instance when a neighbour has a face contact, which lies nearer). Contacts on
// distinct local minima, such as the two faces of a concave corner, are all kept. A nearest point
// closer to an edge or vertex than feature_tolerance (relative to the triangle) is snapped onto
// it, so that triangles sharing a feature agree on it despite rounding. Each contact keeps its
// tangential history from step to step by matching the previous step's contacts of the same
// particle: the same feature, or else the nearest previous contact point within half a radius, so
// that a sphere sliding across triangles keeps its history.
//
// The force of every contact goes to the triangles around its point (triangle_forces()), for the
// pressure maps, and to the vertices of the triangle that carries it (vertex_loads()), for the
// structure's load. A face contact loads its triangle; an edge or vertex contact is shared among
// all the triangles around the feature, each in proportion to the angle it subtends at the
// contact point: pi for every triangle at an edge (equal shares, halves on a two-triangle edge),
// its corner angle at a vertex. That is the part of a small contact patch round the point that
// lies on each triangle, so a sphere pressed on a vertex of a flat mesh loads the triangles as a
// pressure spread evenly round it would, whatever the triangulation (equal shares would give a
// thin triangle as much as a wide one). The angles are those of the mesh at time 0: rigid motion
// keeps them, the structure's strains change them by their own order (1e-4). The split changes
// neither vertex_loads() nor the total force and moment, which depend only on the contact point.
// The mesh moves rigidly with a velocity, or follows the structure through set_vertex_motion().
//
// Call order: prepare() once; update_candidates() at every neighbour-list rebuild (and whenever
// needs_update() says so); then each step: set_vertex_motion() (optional), add_forces(), move().
#include "dem/material_table.h"
#include "dem/particles.h"
#include "dem/vector.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floe::dem
{
  class StateArchive;

  /// The parameters of a triangle-mesh wall, in SI units.
  struct TriangleMeshWallParameters
  {
    std::string                               name = "structure";
    std::vector<Vec3>                         vertices;  ///< [m], at time 0
    /// Vertex indices of each triangle; triangles that share an edge or a vertex must share its
    /// indices (read_stl() merges coincident vertices).
    std::vector<std::array<std::uint32_t, 3>> triangles;
    Material              material{"steel", 2.0e11, 0.3, 7850.0}; ///< the wall's solid
    InteractionProperties interaction;             ///< with the particles: e, mu, mu_r
    Vec3                  velocity = Vec3::Zero(); ///< rigid velocity of every vertex [m/s]
  };

  class TriangleMeshWall
  {
  public:
    using Triangle = std::array<std::uint32_t, 3>;

    /// Relative distance [-] (a barycentric coordinate, or a fraction of an edge) below which a
    /// nearest point is snapped onto an edge or a vertex.
    static constexpr double feature_tolerance = 1.0e-9;

    /// Throws InputError naming the parameter when a value is out of range (empty mesh, vertex
    /// index out of range, degenerate triangle, non-finite vertex or velocity, bad material).
    explicit TriangleMeshWall(TriangleMeshWallParameters parameters);

    /// Coefficients of each particle material against this wall; once, before add_forces().
    void prepare(const MaterialTable &materials);
    /// The law and its coefficients of each particle material against this wall, from prepare().
    const ContactTable &coefficients() const { return coefficients_; }

    /// Candidates: for every particle, the triangles within R + @p skin [m] of its centre (found
    /// through a uniform grid over the triangles). Keeps the contacts (with their tangential
    /// history) of the particles that remain, mapped through @p old_to_new (old slot -> new slot
    /// or invalid_slot; empty when the slots did not change).
    void update_candidates(const ParticleStore              &particles,
                           double                            skin,
                           const std::vector<std::uint32_t> &old_to_new);

    /// True when a vertex moved more than @p skin / 2 [m] since update_candidates(), or when
    /// that was never called.
    bool needs_update(double skin) const;

    /// Adds the load of every genuine contact to particles.force and .torque, and records the
    /// force on each triangle and the total force and moment (about the origin) on the wall.
    /// Allocation-free. @p dt [s].
    void add_forces(ParticleStore &particles, double dt);

    /// Moves every vertex by its velocity * @p dt [s]. A structure that sets the positions
    /// itself through set_vertex_motion() before each add_forces() overrides this.
    void move(double dt);

    /// The structure's surface motion: vertex positions [m] and velocities [m/s], one per vertex.
    void set_vertex_motion(const std::vector<Vec3> &positions, const std::vector<Vec3> &velocities);

    Vec3               total_force() const { return total_force_; }   ///< on the wall [N]
    Vec3               total_moment() const { return total_moment_; } ///< about 0 [N m]
    const std::string &name() const { return name_; }
    const InteractionProperties &interaction() const { return interaction_; } ///< with the particles

    const std::vector<Vec3>     &vertices() const { return vertices_; }                 ///< [m]
    const std::vector<Vec3>     &vertex_velocities() const { return vertex_velocities_; } ///< [m/s]
    const std::vector<Triangle> &triangles() const { return triangles_; }
    /// Each triangle's area where the vertices are now [m^2], computed on each call (no step needs it).
    std::vector<double>          triangle_areas() const;
    /// Force of the particles on each triangle in the last add_forces() [N], an edge or vertex
    /// contact shared among its triangles (see the class comment); they sum to total_force().
    const std::vector<Vec3>     &triangle_forces() const { return triangle_forces_; }
    /// The triangles that the last add_forces() loaded, each once, in the order of the contacts
    /// that load them; every other triangle's force is zero. A monitor that reads the forces
    /// every step visits these instead of the whole mesh.
    const std::vector<std::uint32_t> &loaded_triangles() const { return loaded_triangles_; }

    /// The same forces split among the triangles' vertices by the contact points' barycentric
    /// coordinates [N]: their sum is total_force() and their moment about the origin the moment
    /// of the contact forces at their points (the structure's consistent load, and the power
    /// vertex_loads . vertex_velocities of the ice on it).
    const std::vector<Vec3>     &vertex_loads() const { return vertex_loads_; }

    std::size_t n_contacts() const { return n_contacts_total_; } ///< genuine, last add_forces()
    std::size_t n_candidate_pairs() const { return candidate_triangles_.size(); }

    /// Writes the vertex motion, the candidates, the contacts with their histories and the loads
    /// of the last step to, or reads them from, a checkpoint (dem/checkpoint.h). The mesh must
    /// have as many vertices and triangles as the one that wrote it (System checks it).
    void archive_state(StateArchive &archive);

  private:
    /// One particle–mesh contact, raw (any triangle within R) or genuine (after selection).
    struct Contact
    {
      std::uint32_t feature;                 ///< face t, edge n_t + e or vertex n_t + n_e + v
      std::uint32_t triangle;                ///< its lowest-numbered triangle: barycentric, velocity
      Vec3          point;                   ///< nearest point of the mesh [m]
      Vec3          barycentric;             ///< of point in its triangle [-]
      Vec3          tangential_displacement; ///< delta_t [m]
      Vec3          force;                   ///< on the particle [N]
      Vec3          moment;                  ///< on the particle, about the origin [N m]
      bool          flag;                    ///< scratch: genuine, or matched to history
    };

    static void check(const TriangleMeshWallParameters &parameters);
    void build_features();
    void build_feature_triangles();
    Contact nearest_contact(const Vec3 &centre, std::uint32_t triangle) const;
    std::size_t find_touching(std::size_t k, const Vec3 &centre, double radius);
    std::size_t keep_genuine(std::size_t begin, std::size_t n_raw, const Vec3 &centre);
    void carry_history(std::size_t k, double radius, std::size_t n);
    template <class Law>
    void add_particle_forces(std::size_t k, ParticleStore &particles, double dt,
                             const LawTable<Law> &coefficients);
    void sum_loads();
    void remap_contacts(const std::vector<std::uint32_t> &old_particles,
                        const std::vector<std::uint32_t> &old_offsets,
                        const std::vector<std::uint32_t> &old_to_new);

    std::string                           name_;
    Material                              material_;
    InteractionProperties                 interaction_;
    std::vector<Vec3>                     vertices_;
    std::vector<Triangle>                 triangles_;
    std::vector<Vec3>                     vertex_velocities_;
    std::vector<Vec3>                     vertices_at_update_;
    std::vector<Vec3>                     triangle_forces_;
    std::vector<std::uint32_t>            loaded_triangles_;
    std::vector<std::uint8_t>             triangle_loaded_; ///< 1 where in loaded_triangles_
    std::vector<Vec3>                     vertex_loads_;
    std::vector<std::array<std::uint32_t, 3>> triangle_edges_; ///< edge k joins corners k, k+1
    std::uint32_t                         n_edges_ = 0;
    // The triangles sharing each feature f (compressed rows): feature_triangles_[e] for e in
    // [feature_offsets_[f], feature_offsets_[f + 1]), with its share of the feature's force.
    std::vector<std::uint32_t>            feature_offsets_;
    std::vector<std::uint32_t>            feature_triangles_;
    std::vector<double>                   feature_shares_;
    bool                                  updated_ = false;
    ContactTable                          coefficients_;

    // Candidates (compressed rows): particle candidate_particles_[k] (a slot, ascending) may
    // touch the triangles candidate_triangles_[candidate_offsets_[k] .. candidate_offsets_[k+1]).
    // Its contacts live in the same range of contacts_ (this step) and previous_contacts_.
    std::vector<std::uint32_t> candidate_particles_;
    std::vector<std::uint32_t> candidate_offsets_;
    std::vector<std::uint32_t> candidate_triangles_;
    std::vector<Contact>       contacts_;
    std::vector<Contact>       previous_contacts_;
    std::vector<std::uint32_t> n_contacts_;          ///< per candidate particle, this step
    std::vector<std::uint32_t> n_previous_contacts_; ///< per candidate particle, last step

    Vec3        total_force_      = Vec3::Zero();
    Vec3        total_moment_     = Vec3::Zero();
    std::size_t n_contacts_total_ = 0;
  };
} // namespace floe::dem
