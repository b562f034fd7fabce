#include "dem/wall/triangle_mesh_wall.h"

#include "dem/checkpoint.h"
#include "dem/input_error.h"
#include "dem/wall/wall_contact.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace floe::dem
{
  namespace
  {
    using Triangle = TriangleMeshWall::Triangle;

    constexpr double snap = TriangleMeshWall::feature_tolerance;

    /// A triangle is degenerate when twice its area is below this fraction of its longest edge
    /// squared [-] (an equilateral triangle has sqrt(3)/2): below it, its normal is rounding.
    constexpr double degenerate_shape_ratio = 1.0e-12;

    /// The uniform grid has at most this many cells per triangle [-] (plus a few), so that a
    /// large, sparse mesh does not fill memory with empty cells.
    constexpr double max_cells_per_triangle = 4.0;

    /// Where on a triangle its nearest point lies.
    enum class FeatureKind
    {
      face,
      edge,
      vertex
    };

    struct TriangleNearestPoint
    {
      Vec3        point;
      Vec3        barycentric;
      FeatureKind kind;
      int         corner; ///< edge: joins corners corner and corner + 1; vertex: that corner
    };

    struct SegmentPoint
    {
      Vec3   point;
      double t; ///< from the first end [-], 0 or 1 exactly when snapped onto an end
    };

    /// Nearest point of the segment lo-hi to @p x, snapped onto an end within the tolerance. The
    /// caller passes the end with the lower vertex index as lo, so that every triangle sharing
    /// the edge computes the same point bit for bit and agrees on edge versus vertex.
    SegmentPoint
    nearest_on_segment(const Vec3 &x, const Vec3 &lo, const Vec3 &hi)
    {
      const Vec3   d = hi - lo;
      const double t = (x - lo).dot(d) / d.squaredNorm();
      if (t <= snap)
        return {lo, 0.0};
      if (t >= 1.0 - snap)
        return {hi, 1.0};
      return {lo + t * d, t};
    }

    /// Nearest point of the triangle @p corner (vertex indices @p index) to @p x: the foot of
    /// x in the face when it lies inside by more than the tolerance, else the nearest point of
    /// the three edges (a vertex when it is an edge's end). The edges are compared by their
    /// distance from the foot, not from x: that is the same order, but it keeps the in-plane
    /// differences that the normal distance would swamp in rounding.
    TriangleNearestPoint
    nearest_on_triangle(const Vec3 &x, const std::array<Vec3, 3> &corner, const Triangle &index)
    {
      const Vec3   n         = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      const double n_squared = n.squaredNorm();
      const Vec3   foot      = x - ((x - corner[0]).dot(n) / n_squared) * n;
      Vec3         barycentric;
      for (int k = 0; k < 3; ++k)
        {
          const Vec3 &a  = corner[(k + 1) % 3];
          const Vec3 &b  = corner[(k + 2) % 3];
          barycentric[k] = (b - a).cross(foot - a).dot(n) / n_squared;
        }
      if (barycentric.minCoeff() > snap)
        return {foot, barycentric, FeatureKind::face, 0};

      TriangleNearestPoint best{foot, barycentric, FeatureKind::face, 0};
      double               best_squared = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
        {
          const int          next = (k + 1) % 3;
          const int          lo   = index[k] < index[next] ? k : next;
          const int          hi   = lo == k ? next : k;
          const SegmentPoint s    = nearest_on_segment(x, corner[lo], corner[hi]);
          const double       in_plane_squared = (s.point - foot).squaredNorm();
          if (in_plane_squared >= best_squared)
            continue;
          best_squared = in_plane_squared;
          best.point   = s.point;
          best.barycentric = Vec3::Zero();
          best.barycentric[lo] = 1.0 - s.t;
          best.barycentric[hi] = s.t;
          const bool at_end = s.t == 0.0 || s.t == 1.0;
          best.kind   = at_end ? FeatureKind::vertex : FeatureKind::edge;
          best.corner = at_end ? (s.t == 0.0 ? lo : hi) : k;
        }
      return best;
    }

    /// A uniform grid of cells over the triangles' bounding boxes, for the candidate search:
    /// each cell lists the triangles whose box overlaps it. The cell size is the triangles' mean
    /// extent, grown where the mesh is large and sparse.
    class TriangleBins
    {
    public:
      TriangleBins(const std::vector<Vec3> &vertices, const std::vector<Triangle> &triangles)
      {
        lower_ = upper_ = vertices[triangles[0][0]];
        double extent_sum = 0.0;
        for (const Triangle &t : triangles)
          {
            const auto [lo, hi] = box(vertices, t);
            lower_ = lower_.cwiseMin(lo);
            upper_ = upper_.cwiseMax(hi);
            extent_sum += (hi - lo).maxCoeff();
          }
        cell_size_ = extent_sum / triangles.size();
        const double max_cells = max_cells_per_triangle * triangles.size() + 64.0;
        while (n_cells(cell_size_) > max_cells)
          cell_size_ *= 1.25;
        for (int d = 0; d < 3; ++d)
          n_cells_[d] = static_cast<int>((upper_[d] - lower_[d]) / cell_size_) + 1;
        fill(vertices, triangles);
      }

      /// Calls @p visit(t) for every triangle t in a cell that the box of half-width
      /// @p reach [m] round @p x [m] overlaps (a triangle may come more than once).
      template <typename Visit>
      void
      for_each_near(const Vec3 &x, const double reach, const Visit &visit) const
      {
        std::array<int, 3> first, last;
        for (int d = 0; d < 3; ++d)
          {
            if (x[d] + reach < lower_[d] || x[d] - reach > upper_[d])
              return;
            first[d] = cell_of(x[d] - reach, d);
            last[d]  = cell_of(x[d] + reach, d);
          }
        for (int i = first[0]; i <= last[0]; ++i)
          for (int j = first[1]; j <= last[1]; ++j)
            for (int k = first[2]; k <= last[2]; ++k)
              {
                const std::size_t cell = flat(i, j, k);
                for (std::uint32_t e = cell_offsets_[cell]; e < cell_offsets_[cell + 1]; ++e)
                  visit(cell_triangles_[e]);
              }
      }

    private:
      static std::pair<Vec3, Vec3>
      box(const std::vector<Vec3> &vertices, const Triangle &t)
      {
        const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
        return {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
      }

      double
      n_cells(const double size) const
      {
        double n = 1.0;
        for (int d = 0; d < 3; ++d)
          n *= std::floor((upper_[d] - lower_[d]) / size) + 1.0;
        return n;
      }

      int
      cell_of(const double coordinate, const int d) const
      {
        const double cell = std::floor((coordinate - lower_[d]) / cell_size_);
        return static_cast<int>(std::clamp(cell, 0.0, n_cells_[d] - 1.0));
      }

      std::size_t
      flat(const int i, const int j, const int k) const
      {
        return (static_cast<std::size_t>(i) * n_cells_[1] + j) * n_cells_[2] + k;
      }

      /// Counting sort of the triangles into the cells their boxes overlap.
      void
      fill(const std::vector<Vec3> &vertices, const std::vector<Triangle> &triangles)
      {
        const std::size_t n = static_cast<std::size_t>(n_cells_[0]) * n_cells_[1] * n_cells_[2];
        cell_offsets_.assign(n + 1, 0);
        for (int pass = 0; pass < 2; ++pass)
          {
            std::vector<std::uint32_t> next(cell_offsets_.begin(), cell_offsets_.end() - 1);
            for (std::uint32_t t = 0; t < triangles.size(); ++t)
              for_each_cell(vertices, triangles[t], [&](const std::size_t cell) {
                if (pass == 0)
                  ++cell_offsets_[cell + 1];
                else
                  cell_triangles_[next[cell]++] = t;
              });
            if (pass == 0)
              {
                for (std::size_t c = 0; c < n; ++c)
                  cell_offsets_[c + 1] += cell_offsets_[c];
                cell_triangles_.resize(cell_offsets_[n]);
              }
          }
      }

      template <typename Visit>
      void
      for_each_cell(const std::vector<Vec3> &vertices, const Triangle &t, const Visit &visit) const
      {
        const auto [lo, hi] = box(vertices, t);
        for (int i = cell_of(lo[0], 0); i <= cell_of(hi[0], 0); ++i)
          for (int j = cell_of(lo[1], 1); j <= cell_of(hi[1], 1); ++j)
            for (int k = cell_of(lo[2], 2); k <= cell_of(hi[2], 2); ++k)
              visit(flat(i, j, k));
      }

      Vec3                       lower_, upper_;
      double                     cell_size_;
      std::array<int, 3>         n_cells_;
      std::vector<std::uint32_t> cell_offsets_;
      std::vector<std::uint32_t> cell_triangles_;
    };

    /// Throws InputError when a vertex index of the triangle @p name is out of range or when
    /// the triangle is degenerate.
    void
    check_triangle(const std::string       &name,
                   const Triangle          &index,
                   const std::vector<Vec3> &vertices)
    {
      for (int k = 0; k < 3; ++k)
        require_in_range(name + " vertex index", index[k], "", 0.0, Bound::closed,
                         vertices.size() - 1.0, Bound::closed);
      const Vec3  &a = vertices[index[0]], &b = vertices[index[1]], &c = vertices[index[2]];
      const double longest_squared =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      require_in_range(name + " (vertices " + std::to_string(index[0]) + ", " +
                         std::to_string(index[1]) + ", " + std::to_string(index[2]) +
                         "): twice its area over its longest edge squared",
                       (b - a).cross(c - a).norm() / longest_squared, "", degenerate_shape_ratio,
                       Bound::open, HUGE_VAL, Bound::open);
    }
  } // namespace

  TriangleMeshWall::TriangleMeshWall(TriangleMeshWallParameters parameters)
  {
    check(parameters);
    name_        = std::move(parameters.name);
    material_    = parameters.material;
    interaction_ = parameters.interaction;
    vertices_    = std::move(parameters.vertices);
    triangles_   = std::move(parameters.triangles);
    vertex_velocities_.assign(vertices_.size(), parameters.velocity);
    triangle_forces_.assign(triangles_.size(), Vec3::Zero());
    triangle_loaded_.assign(triangles_.size(), 0);
    loaded_triangles_.reserve(triangles_.size());
    vertex_loads_.assign(vertices_.size(), Vec3::Zero());
    build_features();
  }

  void
  TriangleMeshWall::check(const TriangleMeshWallParameters &parameters)
  {
    const std::string prefix = "triangle mesh wall '" + parameters.name + "': ";
    if (parameters.vertices.empty() || parameters.triangles.empty())
      throw InputError(prefix + "the mesh has " + std::to_string(parameters.vertices.size()) +
                       " vertices and " + std::to_string(parameters.triangles.size()) +
                       " triangles; it needs at least one triangle");
    for (std::size_t v = 0; v < parameters.vertices.size(); ++v)
      require_finite(prefix + "vertex " + std::to_string(v), parameters.vertices[v], "m");
    require_finite(prefix + "velocity", parameters.velocity, "m/s");
    parameters.material.check();
    parameters.interaction.check(parameters.name);
    for (std::size_t t = 0; t < parameters.triangles.size(); ++t)
      check_triangle(prefix + "triangle " + std::to_string(t), parameters.triangles[t],
                     parameters.vertices);
    // Feature numbers (faces, edges <= 3 per face, vertices) must fit in 32 bits.
    const double n_features = 4.0 * parameters.triangles.size() + parameters.vertices.size();
    require_in_range(prefix + "number of features (4 per triangle + vertices)", n_features, "",
                     0.0, Bound::open, std::numeric_limits<std::uint32_t>::max(), Bound::open);
  }

  /// Numbers the edges (a pair of vertex indices shared by any number of triangles), then lists
  /// the triangles sharing each feature (build_feature_triangles()).
  void
  TriangleMeshWall::build_features()
  {
    struct EdgeEntry
    {
      std::uint32_t lo, hi, triangle, corner;
    };
    std::vector<EdgeEntry> entries;
    for (std::uint32_t t = 0; t < triangles_.size(); ++t)
      for (std::uint32_t k = 0; k < 3; ++k)
        {
          const std::uint32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
          entries.push_back({std::min(a, b), std::max(a, b), t, k});
        }
    std::sort(entries.begin(), entries.end(), [](const EdgeEntry &x, const EdgeEntry &y) {
      return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
    });
    triangle_edges_.resize(triangles_.size());
    n_edges_ = 0;
    for (std::size_t e = 0; e < entries.size(); ++e)
      {
        const bool new_edge =
          e == 0 || entries[e].lo != entries[e - 1].lo || entries[e].hi != entries[e - 1].hi;
        n_edges_ += new_edge;
        triangle_edges_[entries[e].triangle][entries[e].corner] = n_edges_ - 1;
      }
    build_feature_triangles();
  }

  /// The triangles of every feature, in ascending order, and their shares of its force: 1 for a
  /// face, equal for an edge, the corner angles over their sum for a vertex (the class comment).
  void
  TriangleMeshWall::build_feature_triangles()
  {
    const std::uint32_t n_triangles = triangles_.size();
    const std::size_t   n_features  = n_triangles + n_edges_ + vertices_.size();
    // A counting sort of (feature, triangle, angle) by feature; triangles come in ascending order.
    std::vector<double> angle_sum(n_features, 0.0);
    feature_offsets_.assign(n_features + 1, 0);
    const auto for_each_feature = [&](const auto &visit) {
      for (std::uint32_t t = 0; t < n_triangles; ++t)
        {
          visit(t, t, 1.0);
          for (int k = 0; k < 3; ++k)
            visit(n_triangles + triangle_edges_[t][k], t, 1.0);
          for (int k = 0; k < 3; ++k)
            {
              const Vec3 &corner = vertices_[triangles_[t][k]];
              const Vec3  a = vertices_[triangles_[t][(k + 1) % 3]] - corner;
              const Vec3  b = vertices_[triangles_[t][(k + 2) % 3]] - corner;
              visit(n_triangles + n_edges_ + triangles_[t][k], t, std::atan2(a.cross(b).norm(), a.dot(b)));
            }
        }
    };
    for_each_feature([&](const std::size_t f, std::uint32_t, const double angle) {
      ++feature_offsets_[f + 1];
      angle_sum[f] += angle;
    });
    for (std::size_t f = 0; f < n_features; ++f)
      feature_offsets_[f + 1] += feature_offsets_[f];
    feature_triangles_.resize(feature_offsets_.back());
    feature_shares_.resize(feature_offsets_.back());
    std::vector<std::uint32_t> next(feature_offsets_.begin(), feature_offsets_.end() - 1);
    for_each_feature([&](const std::size_t f, const std::uint32_t t, const double angle) {
      feature_triangles_[next[f]] = t;
      feature_shares_[next[f]++]  = angle / angle_sum[f];
    });
  }

  std::vector<double>
  TriangleMeshWall::triangle_areas() const
  {
    std::vector<double> areas(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t)
      {
        const Vec3 &a = vertices_[triangles_[t][0]];
        areas[t]      = 0.5 * (vertices_[triangles_[t][1]] - a).cross(vertices_[triangles_[t][2]] - a).norm();
      }
    return areas;
  }

  void
  TriangleMeshWall::prepare(const MaterialTable &materials)
  {
    coefficients_ = materials.with_wall(material_, interaction_);
  }

  TriangleMeshWall::Contact
  TriangleMeshWall::nearest_contact(const Vec3 &centre, const std::uint32_t t) const
  {
    const Triangle &index = triangles_[t];
    const TriangleNearestPoint nearest = nearest_on_triangle(
      centre, {vertices_[index[0]], vertices_[index[1]], vertices_[index[2]]}, index);
    const std::uint32_t n_triangles = triangles_.size();
    std::uint32_t       feature     = t;
    if (nearest.kind == FeatureKind::edge)
      feature = n_triangles + triangle_edges_[t][nearest.corner];
    else if (nearest.kind == FeatureKind::vertex)
      feature = n_triangles + n_edges_ + index[nearest.corner];
    return {feature, t, nearest.point, nearest.barycentric, Vec3::Zero(), Vec3::Zero(),
            Vec3::Zero(), false};
  }

  void
  TriangleMeshWall::update_candidates(const ParticleStore              &particles,
                                      const double                      skin,
                                      const std::vector<std::uint32_t> &old_to_new)
  {
    const TriangleBins         bins(vertices_, triangles_);
    std::vector<std::uint32_t> old_particles = std::move(candidate_particles_);
    std::vector<std::uint32_t> old_offsets   = std::move(candidate_offsets_);
    std::vector<std::uint32_t> last_visitor(triangles_.size(), invalid_slot);
    candidate_particles_.clear();
    candidate_offsets_.assign(1, 0);
    candidate_triangles_.clear();
    for (std::uint32_t i = 0; i < particles.size(); ++i)
      {
        const Vec3  &centre = particles.position[i];
        const double reach  = particles.radius[i] + skin;
        const auto   first  = candidate_triangles_.size();
        bins.for_each_near(centre, reach, [&](const std::uint32_t t) {
          if (last_visitor[t] == i)
            return;
          last_visitor[t] = i;
          if ((nearest_contact(centre, t).point - centre).squaredNorm() <= reach * reach)
            candidate_triangles_.push_back(t);
        });
        if (candidate_triangles_.size() == first)
          continue;
        std::sort(candidate_triangles_.begin() + first, candidate_triangles_.end());
        candidate_particles_.push_back(i);
        candidate_offsets_.push_back(candidate_triangles_.size());
      }
    remap_contacts(old_particles, old_offsets, old_to_new);
    vertices_at_update_ = vertices_;
    updated_            = true;
  }

  /// Moves the last step's contacts of the particles that stay candidates into the new layout,
  /// so that add_forces() finds their histories.
  void
  TriangleMeshWall::remap_contacts(const std::vector<std::uint32_t> &old_particles,
                                   const std::vector<std::uint32_t> &old_offsets,
                                   const std::vector<std::uint32_t> &old_to_new)
  {
    std::vector<Contact>       remapped(candidate_triangles_.size());
    std::vector<std::uint32_t> n_remapped(candidate_particles_.size(), 0);
    for (std::size_t j = 0; j < old_particles.size(); ++j)
      {
        const std::uint32_t slot =
          old_to_new.empty() ? old_particles[j] : old_to_new.at(old_particles[j]);
        const auto found =
          std::lower_bound(candidate_particles_.begin(), candidate_particles_.end(), slot);
        if (slot == invalid_slot || found == candidate_particles_.end() || *found != slot)
          continue;
        const std::size_t k        = found - candidate_particles_.begin();
        const std::size_t capacity = candidate_offsets_[k + 1] - candidate_offsets_[k];
        const std::size_t n        = std::min<std::size_t>(n_contacts_[j], capacity);
        std::copy_n(contacts_.begin() + old_offsets[j], n,
                    remapped.begin() + candidate_offsets_[k]);
        n_remapped[k] = n;
      }
    contacts_.swap(remapped);
    n_contacts_.swap(n_remapped);
    previous_contacts_.resize(contacts_.size());
    n_previous_contacts_.assign(n_contacts_.size(), 0);
  }

  bool
  TriangleMeshWall::needs_update(const double skin) const
  {
    if (!updated_)
      return true;
    const double limit_squared = 0.25 * skin * skin;
    for (std::size_t v = 0; v < vertices_.size(); ++v)
      if ((vertices_[v] - vertices_at_update_[v]).squaredNorm() > limit_squared)
        return true;
    return false;
  }

  void
  TriangleMeshWall::add_forces(ParticleStore &particles, const double dt)
  {
    contacts_.swap(previous_contacts_);
    n_contacts_.swap(n_previous_contacts_);
    std::visit(
      [&](const auto &table) {
        assert(!table.entries.empty() && "prepare() must come before add_forces()");
#pragma omp parallel for schedule(dynamic, 16) \
  if (candidate_particles_.size() >= min_candidates_per_parallel_loop)
        for (std::size_t k = 0; k < candidate_particles_.size(); ++k)
          add_particle_forces(k, particles, dt, table);
      },
      coefficients_);
    sum_loads();
  }

  /// All contacts of candidate particle k in this step: the triangles within R, the genuine
  /// contacts among them, their histories, and their loads on the particle (@p coefficients:
  /// the law and its coefficients per particle material).
  template <class Law>
  void
  TriangleMeshWall::add_particle_forces(const std::size_t k, ParticleStore &particles,
                                        const double dt, const LawTable<Law> &coefficients)
  {
    const std::uint32_t i      = candidate_particles_[k];
    const Vec3          centre = particles.position[i];
    const double        radius = particles.radius[i];
    assert(i < particles.size() && particles.material[i] < coefficients.entries.size());
    const std::size_t begin = candidate_offsets_[k];
    const std::size_t n     = keep_genuine(begin, find_touching(k, centre, radius), centre);
    carry_history(k, radius, n);
    const typename Law::Coefficients &c = coefficients(particles.material[i], 0);
    for (std::size_t a = begin; a < begin + n; ++a)
      {
        Contact       &contact  = contacts_[a];
        const Vec3     to_point = contact.point - centre;
        const double   distance = to_point.norm();
        const Triangle &index   = triangles_[contact.triangle];
        const Vec3 wall_velocity = contact.barycentric[0] * vertex_velocities_[index[0]] +
                                   contact.barycentric[1] * vertex_velocities_[index[1]] +
                                   contact.barycentric[2] * vertex_velocities_[index[2]];
        const WallContactLoad load =
          wall_contact_load(coefficients.law, c, particles, i, to_point / distance,
                            radius - distance, wall_velocity, dt, contact.tangential_displacement);
        contact.force  = load.force;
        contact.moment = load.moment_about_origin;
        particles.force[i] += load.force;
        particles.torque[i] += load.torque;
      }
    n_contacts_[k] = n;
  }

  /// Writes the raw contacts of candidate particle k (its candidate triangles whose nearest
  /// point is within @p radius [m] of @p centre [m], and not at the centre itself) into its
  /// range of contacts_; returns how many.
  std::size_t
  TriangleMeshWall::find_touching(const std::size_t k, const Vec3 &centre, const double radius)
  {
    const std::size_t begin = candidate_offsets_[k];
    std::size_t       n     = 0;
    for (std::size_t e = begin; e < candidate_offsets_[k + 1]; ++e)
      {
        const Contact contact          = nearest_contact(centre, candidate_triangles_[e]);
        const double  distance_squared = (contact.point - centre).squaredNorm();
        if (distance_squared < radius * radius && distance_squared > 0.0)
          contacts_[begin + n++] = contact;
      }
    return n;
  }

  /// Keeps, among the @p n_raw raw contacts from @p begin, the genuine ones (see the class
  /// comment): a feature reported by all the triangles that share it, once. Should rounding
  /// leave none of a particle's raw contacts standing, the nearest is kept, so that a touching
  /// particle always feels the mesh. Compacts them to the front; returns how many.
  std::size_t
  TriangleMeshWall::keep_genuine(const std::size_t begin, const std::size_t n_raw,
                                 const Vec3 &centre)
  {
    bool        any_genuine = false;
    std::size_t nearest     = begin;
    for (std::size_t a = begin; a < begin + n_raw; ++a)
      {
        Contact      &contact = contacts_[a];
        std::uint32_t count   = 0;
        bool          first   = true;
        for (std::size_t b = begin; b < begin + n_raw; ++b)
          if (contacts_[b].feature == contact.feature)
            {
              ++count;
              first = first && b >= a;
            }
        const std::uint32_t n_sharing =
          feature_offsets_[contact.feature + 1] - feature_offsets_[contact.feature];
        contact.flag = first && count == n_sharing;
        any_genuine  = any_genuine || contact.flag;
        const double distance_squared = (contact.point - centre).squaredNorm();
        if (distance_squared < (contacts_[nearest].point - centre).squaredNorm())
          nearest = a;
      }
    if (n_raw > 0 && !any_genuine)
      contacts_[nearest].flag = true;
    std::size_t n = 0;
    for (std::size_t a = begin; a < begin + n_raw; ++a)
      if (contacts_[a].flag)
        contacts_[begin + n++] = contacts_[a];
    return n;
  }

  /// Gives each of the @p n contacts of candidate particle k the history of the previous step's
  /// contact it continues: the same feature, or else the nearest unclaimed previous contact
  /// point within half the @p radius [m]. A contact that continues none starts from zero.
  void
  TriangleMeshWall::carry_history(const std::size_t k, const double radius, const std::size_t n)
  {
    const std::size_t begin      = candidate_offsets_[k];
    const std::size_t end        = begin + n;
    const std::size_t previous_end = begin + n_previous_contacts_[k];
    for (std::size_t p = begin; p < previous_end; ++p)
      previous_contacts_[p].flag = false;
    for (std::size_t a = begin; a < end; ++a)
      {
        Contact &contact = contacts_[a];
        contact.flag     = false;
        for (std::size_t p = begin; p < previous_end && !contact.flag; ++p)
          if (!previous_contacts_[p].flag && previous_contacts_[p].feature == contact.feature)
            {
              contact.tangential_displacement = previous_contacts_[p].tangential_displacement;
              contact.flag = previous_contacts_[p].flag = true;
            }
      }
    const double reach_squared = 0.25 * radius * radius;
    for (std::size_t a = begin; a < end; ++a)
      {
        Contact &contact = contacts_[a];
        if (contact.flag)
          continue;
        std::size_t best         = previous_end;
        double      best_squared = reach_squared;
        for (std::size_t p = begin; p < previous_end; ++p)
          {
            const double distance_squared =
              (previous_contacts_[p].point - contact.point).squaredNorm();
            if (!previous_contacts_[p].flag && distance_squared < best_squared)
              {
                best         = p;
                best_squared = distance_squared;
              }
          }
        if (best == previous_end)
          continue;
        contact.tangential_displacement = previous_contacts_[best].tangential_displacement;
        previous_contacts_[best].flag   = true;
      }
  }

  /// Sums, serially and in a fixed order, the force on each triangle (shared among the triangles
  /// of an edge or vertex contact's feature), on each vertex and the totals on the wall.
  void
  TriangleMeshWall::sum_loads()
  {
    // only the triangles loaded in the last step carry a force to clear
    for (const std::uint32_t t : loaded_triangles_)
      triangle_forces_[t] = Vec3::Zero(), triangle_loaded_[t] = 0;
    loaded_triangles_.clear();
    std::fill(vertex_loads_.begin(), vertex_loads_.end(), Vec3::Zero());
    total_force_      = Vec3::Zero();
    total_moment_     = Vec3::Zero();
    n_contacts_total_ = 0;
    for (std::size_t k = 0; k < candidate_particles_.size(); ++k)
      for (std::size_t a = candidate_offsets_[k]; a < candidate_offsets_[k] + n_contacts_[k]; ++a)
        {
          const Contact  &c = contacts_[a];
          const Triangle &t = triangles_[c.triangle];
          for (std::uint32_t e = feature_offsets_[c.feature]; e < feature_offsets_[c.feature + 1]; ++e)
            {
              const std::uint32_t loaded = feature_triangles_[e];
              if (!triangle_loaded_[loaded])
                triangle_loaded_[loaded] = 1, loaded_triangles_.push_back(loaded);
              triangle_forces_[loaded] -= feature_shares_[e] * c.force;
            }
          for (int corner = 0; corner < 3; ++corner)
            vertex_loads_[t[corner]] -= c.barycentric[corner] * c.force;
          total_force_ -= contacts_[a].force;
          total_moment_ -= contacts_[a].moment;
          ++n_contacts_total_;
        }
  }

  void
  TriangleMeshWall::move(const double dt)
  {
    for (std::size_t v = 0; v < vertices_.size(); ++v)
      vertices_[v] += vertex_velocities_[v] * dt;
  }

  // Only this step's contacts are stored: add_forces() begins by making them the previous ones,
  // so the other buffers are scratch, sized as remap_contacts() leaves them.
  void
  TriangleMeshWall::archive_state(StateArchive &archive)
  {
    archive(vertices_);
    archive(vertex_velocities_);
    archive(vertices_at_update_);
    archive(updated_);
    archive(candidate_particles_);
    archive(candidate_offsets_);
    archive(candidate_triangles_);
    archive(contacts_);
    archive(n_contacts_);
    archive(triangle_forces_);
    archive(vertex_loads_);
    archive(total_force_);
    archive(total_moment_);
    archive(n_contacts_total_);
    if (archive.reading())
      {
        previous_contacts_.resize(contacts_.size());
        n_previous_contacts_.assign(n_contacts_.size(), 0);
        // the loads again from the contacts (the same sums in the same order), which lists the
        // loaded triangles
        std::fill(triangle_forces_.begin(), triangle_forces_.end(), Vec3::Zero());
        std::fill(triangle_loaded_.begin(), triangle_loaded_.end(), 0);
        loaded_triangles_.clear();
        sum_loads();
      }
  }

  void
  TriangleMeshWall::set_vertex_motion(const std::vector<Vec3> &positions,
                                      const std::vector<Vec3> &velocities)
  {
    if (positions.size() != vertices_.size() || velocities.size() != vertices_.size())
      throw InputError("triangle mesh wall '" + name_ + "': the motion gives " +
                       std::to_string(positions.size()) + " positions and " +
                       std::to_string(velocities.size()) + " velocities for " +
                       std::to_string(vertices_.size()) + " vertices");
    vertices_          = positions;
    vertex_velocities_ = velocities;
  }
} // namespace floe::dem
