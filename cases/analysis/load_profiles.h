#pragma once
// Where on the structure the ice pushes (physics.md section 8): the depth profile, the force on
// the ring of the surface at each depth (integrated round the circumference), and the polar
// profile, the force on each sector round the axis (integrated over depth), each as its time
// average and its maximum over time; and the pressure map, the mean and maximum over time of
// each triangle's pressure (the normal component of its force over its area). Every DEM step of
// the analysis window is added (the study's Eqs. 14 and 15), so that the maxima are those of
// every step. A triangle belongs to the ring and the sector of its centroid at rest; the polar
// angle is measured round the structure's axis from the upstream side (the side the ice comes
// from, -x), positive towards +y, in (-180, 180] degrees.
#include "dem/vector.h"

#include <array>
#include <cstdint>
#include <vector>

namespace floe::cases::analysis
{
  /// Bins of equal width over [lower, upper): the index of a value, clamped to the range.
  struct Bins
  {
    double lower = 0.0, upper = 1.0;
    int    n     = 1;

    int    index(double x) const;
    double centre(int k) const { return lower + (k + 0.5) * (upper - lower) / n; }
  };

  /// One profile's accumulation: per bin, the sum over steps of the bin's force vector and the
  /// maximum over steps of its magnitude.
  struct ProfileSums
  {
    std::vector<dem::Vec3> force_sum;     ///< [N s/step]
    std::vector<double>    magnitude_sum; ///< sum over steps of |F_bin| [N]
    std::vector<double>    magnitude_max; ///< [N]
  };

  class LoadProfiles
  {
  public:
    using Triangle = std::array<std::uint32_t, 3>;

    /// The profiles of the surface @p vertices [m], @p triangles, round the vertical axis through
    /// @p axis (x, y) [m], in depth bins of @p depth_bin_height [m] and polar sectors of
    /// @p sector_width_deg [degrees].
    LoadProfiles(const std::vector<dem::Vec3> &vertices, const std::vector<Triangle> &triangles,
                 const dem::Vec3 &axis, double depth_bin_height, double sector_width_deg);

    /// Adds one step's force on each triangle [N] (one per triangle, in the mesh's order), of
    /// which only the @p loaded triangles (each once) may be non-zero.
    void add_step(const std::vector<dem::Vec3> &triangle_forces, const std::vector<std::uint32_t> &loaded);

    /// The force of one step in each depth bin and each sector [N]: each sums to the total.
    void bin_forces(const std::vector<dem::Vec3> &triangle_forces, const std::vector<std::uint32_t> &loaded,
                    std::vector<dem::Vec3> &depth, std::vector<dem::Vec3> &polar) const;

    const Bins        &depth_bins() const { return depth_bins_; } ///< z [m]
    const Bins        &polar_bins() const { return polar_bins_; } ///< angle [degrees]
    const ProfileSums &depth() const { return depth_; }
    const ProfileSums &polar() const { return polar_; }
    std::uint64_t      n_steps() const { return n_steps_; }

    /// The sum over steps of each triangle's pressure [Pa], and its maximum [Pa].
    const std::vector<double> &pressure_sum() const { return pressure_sum_; }
    const std::vector<double> &pressure_max() const { return pressure_max_; }

    /// The state that goes through a checkpoint.
    template <class Archive>
    void
    archive_state(Archive &archive)
    {
      for (ProfileSums *p : {&depth_, &polar_})
        archive(p->force_sum), archive(p->magnitude_sum), archive(p->magnitude_max);
      archive(pressure_sum_), archive(pressure_max_), archive(n_steps_);
    }

  private:
    static void add_magnitudes(const std::vector<dem::Vec3> &bin_force, ProfileSums &sums);

    Bins                   depth_bins_, polar_bins_;
    std::vector<int>       depth_bin_, polar_bin_;  ///< of each triangle
    std::vector<dem::Vec3> unit_normal_;            ///< of each triangle at rest
    std::vector<double>    inverse_area_;           ///< [1/m^2]
    ProfileSums            depth_, polar_;
    std::vector<double>    pressure_sum_, pressure_max_;
    std::vector<dem::Vec3> depth_step_, polar_step_; ///< scratch of one step
    std::uint64_t          n_steps_ = 0;
  };
} // namespace floe::cases::analysis
