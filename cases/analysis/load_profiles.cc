#include "cases/analysis/load_profiles.h"

#include <algorithm>
#include <cmath>

namespace floe::cases::analysis
{
  using dem::Vec3;

  int
  Bins::index(const double x) const
  {
    const int k = static_cast<int>(std::floor((x - lower) / (upper - lower) * n));
    return std::clamp(k, 0, n - 1);
  }

  namespace
  {
    /// Bins of @p width covering [lower, upper], their edges on multiples of the width (so that
    /// one lies at the waterline, z = 0, and one at 0 degrees).
    Bins
    bins_over(const double lower, const double upper, const double width)
    {
      Bins b;
      b.lower = std::floor(lower / width + 1e-9) * width;
      b.n     = std::max(1, static_cast<int>(std::ceil((upper - b.lower) / width - 1e-9)));
      b.upper = b.lower + b.n * width;
      return b;
    }

    void
    resize(ProfileSums &sums, const int n)
    {
      sums.force_sum.assign(n, Vec3::Zero());
      sums.magnitude_sum.assign(n, 0.0);
      sums.magnitude_max.assign(n, 0.0);
    }
  } // namespace

  LoadProfiles::LoadProfiles(const std::vector<Vec3> &vertices, const std::vector<Triangle> &triangles,
                             const Vec3 &axis, const double depth_bin_height, const double sector_width_deg)
  {
    std::vector<Vec3> centroid;
    double            z_min = HUGE_VAL, z_max = -HUGE_VAL;
    for (const Triangle &t : triangles)
      {
        const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
        const Vec3  n = (b - a).cross(c - a);
        centroid.push_back((a + b + c) / 3.0);
        unit_normal_.push_back(n.normalized());
        inverse_area_.push_back(2.0 / n.norm());
        z_min = std::min(z_min, centroid.back().z()), z_max = std::max(z_max, centroid.back().z());
      }
    depth_bins_ = bins_over(z_min, z_max, depth_bin_height);
    polar_bins_ = bins_over(-180.0, 180.0, sector_width_deg);
    for (const Vec3 &c : centroid)
      {
        depth_bin_.push_back(depth_bins_.index(c.z()));
        const double angle = std::atan2(c.y() - axis.y(), -(c.x() - axis.x())) * 180.0 / M_PI;
        polar_bin_.push_back(polar_bins_.index(angle));
      }
    resize(depth_, depth_bins_.n), resize(polar_, polar_bins_.n);
    pressure_sum_.assign(triangles.size(), 0.0);
    pressure_max_.assign(triangles.size(), 0.0);
  }

  void
  LoadProfiles::bin_forces(const std::vector<Vec3> &triangle_forces, const std::vector<std::uint32_t> &loaded,
                           std::vector<Vec3> &depth, std::vector<Vec3> &polar) const
  {
    depth.assign(depth_bins_.n, Vec3::Zero());
    polar.assign(polar_bins_.n, Vec3::Zero());
    for (const std::uint32_t t : loaded)
      {
        depth[depth_bin_[t]] += triangle_forces[t];
        polar[polar_bin_[t]] += triangle_forces[t];
      }
  }

  void
  LoadProfiles::add_magnitudes(const std::vector<Vec3> &bin_force, ProfileSums &sums)
  {
    for (std::size_t k = 0; k < bin_force.size(); ++k)
      {
        const double m = bin_force[k].norm();
        sums.force_sum[k] += bin_force[k];
        sums.magnitude_sum[k] += m;
        sums.magnitude_max[k] = std::max(sums.magnitude_max[k], m);
      }
  }

  void
  LoadProfiles::add_step(const std::vector<Vec3> &triangle_forces, const std::vector<std::uint32_t> &loaded)
  {
    bin_forces(triangle_forces, loaded, depth_step_, polar_step_);
    add_magnitudes(depth_step_, depth_);
    add_magnitudes(polar_step_, polar_);
    for (const std::uint32_t t : loaded)
      {
        const double p = std::abs(triangle_forces[t].dot(unit_normal_[t])) * inverse_area_[t];
        pressure_sum_[t] += p;
        pressure_max_[t] = std::max(pressure_max_[t], p);
      }
    ++n_steps_;
  }
} // namespace floe::cases::analysis
