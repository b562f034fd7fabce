#include "structure/elastic_model.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace floe::structure
{
  using namespace dealii;

  namespace
  {
    /// A constrained (clamped) DoF keeps its stiffness diagonal; its mass diagonal is set so
    /// that the spurious eigenvalue K_ii / M_ii it creates lies far above any physical one.
    constexpr double constrained_eigenvalue = 1.0e20; // [1/s^2]

    /// Von Mises stress sqrt(3/2 s:s) of the displacement field, for DataOut.
    class VonMisesStress : public DataPostprocessorScalar<3>
    {
    public:
      explicit VonMisesStress(const ElasticMaterial &material)
        : DataPostprocessorScalar<3>("von_mises_stress", update_gradients)
        , lambda_(material.lame_lambda())
        , mu_(material.shear_modulus())
      {}

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<3> &input,
                                 std::vector<Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < input.solution_gradients.size(); ++q)
          {
            Tensor<2, 3> gradient;
            for (unsigned int c = 0; c < 3; ++c)
              gradient[c] = input.solution_gradients[q][c];
            const SymmetricTensor<2, 3> strain = symmetrize(gradient);
            const SymmetricTensor<2, 3> stress =
              lambda_ * trace(strain) * unit_symmetric_tensor<3>() + 2.0 * mu_ * strain;
            const SymmetricTensor<2, 3> s = deviator(stress);
            computed[q](0) = std::sqrt(1.5 * (s * s));
          }
      }

    private:
      double lambda_, mu_;
    };
  } // namespace

  double
  quadratic_form(const TrilinosWrappers::SparseMatrix &a, const FeVector &x)
  {
    FeVector ax(x.size());
    a.vmult(ax, x);
    return x * ax;
  }

  void
  SurfaceInterpolation::add_point_forces(const std::vector<Eigen::Vector3d> &forces, FeVector &f) const
  {
    double *const to = f.begin(); // one process: the local entries are all of them
    for (std::size_t k = 0; k < n_points(); ++k)
      for (std::uint32_t e = offsets[k]; e < offsets[k + 1]; ++e)
        for (unsigned int c = 0; c < 3; ++c)
          to[node_dofs[e][c]] += values[e] * forces[k][c];
  }

  void
  SurfaceInterpolation::evaluate(const FeVector &u, std::vector<Eigen::Vector3d> &at_points) const
  {
    evaluate_fields<1>({u.begin()}, {&at_points});
  }

  void
  SurfaceInterpolation::evaluate(const FeVector &u, const FeVector &v, std::vector<Eigen::Vector3d> &u_at_points,
                                 std::vector<Eigen::Vector3d> &v_at_points) const
  {
    evaluate_fields<2>({u.begin(), v.begin()}, {&u_at_points, &v_at_points});
  }

  template <std::size_t n_fields>
  void
  SurfaceInterpolation::evaluate_fields(const std::array<const double *, n_fields> &fields,
                                        const std::array<std::vector<Eigen::Vector3d> *, n_fields> &at_points) const
  {
    for (std::vector<Eigen::Vector3d> *points : at_points)
      points->resize(n_points());
    for (std::size_t k = 0; k < n_points(); ++k)
      {
        std::array<Eigen::Vector3d, n_fields> sums;
        sums.fill(Eigen::Vector3d::Zero());
        for (std::uint32_t e = offsets[k]; e < offsets[k + 1]; ++e)
          {
            const auto &d = node_dofs[e];
            for (std::size_t i = 0; i < n_fields; ++i)
              sums[i] += values[e] * Eigen::Vector3d(fields[i][d[0]], fields[i][d[1]], fields[i][d[2]]);
          }
        for (std::size_t i = 0; i < n_fields; ++i)
          (*at_points[i])[k] = sums[i];
      }
  }

  ElasticModel::ElasticModel(const Triangulation<3> &triangulation, const Mapping<3> &mapping,
                             const unsigned int degree, const ElasticMaterial &material,
                             const Supports &supports)
    : mapping_(mapping)
    , material_(material)
    , fe_(FE_Q<3>(degree), 3)
    , dof_handler_(triangulation)
    , lumped_mass_(supports.mass_boundary != numbers::invalid_boundary_id ? supports.lumped_mass : 0.0)
    , has_added_mass_(std::any_of(supports.added_mass.begin(), supports.added_mass.end(),
                                  [](const AddedMass &a) { return a.density > 0.0; }))
  {
    Timer timer;
    dof_handler_.distribute_dofs(fe_);
    if (supports.clamped != numbers::invalid_boundary_id)
      VectorTools::interpolate_boundary_values(mapping_, dof_handler_, supports.clamped,
                                               Functions::ZeroFunction<3>(3), constraints_);
    constraints_.close();
    DynamicSparsityPattern pattern(dof_handler_.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler_, pattern, constraints_, false);
    mass_.reinit(pattern);
    stiffness_.reinit(pattern);
    if (has_added_mass_)
      added_mass_.reinit(pattern);
    assemble(supports);
    assembly_seconds_ = timer.wall_time();
  }

  FeVector
  ElasticModel::make_vector() const
  {
    return FeVector(dof_handler_.n_dofs());
  }

  void
  ElasticModel::assemble(const Supports &supports)
  {
    const unsigned int degree = fe_.degree;
    const QGauss<3>    quadrature(degree + 1);
    const QGauss<2>    face_quadrature(degree + 1);
    FEValues<3>     fe_values(mapping_, fe_, quadrature, update_values | update_gradients | update_JxW_values);
    FEFaceValues<3> face_values(mapping_, fe_, face_quadrature,
                                update_values | update_JxW_values | update_normal_vectors | update_quadrature_points);
    const FEValuesExtractors::Vector displacement(0);

    const auto on = [](const auto &face, const types::boundary_id id) {
      return id != numbers::invalid_boundary_id && face->at_boundary() && face->boundary_id() == id;
    };
    double mass_area = 0.0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (on(cell->face(f), supports.mass_boundary))
          {
            face_values.reinit(cell, f);
            for (unsigned int q = 0; q < face_quadrature.size(); ++q)
              mass_area += face_values.JxW(q);
          }
    const double surface_density = mass_area > 0.0 ? supports.lumped_mass / mass_area : 0.0;

    const unsigned int n = fe_.n_dofs_per_cell();
    const double lambda = material_.lame_lambda(), mu = material_.shear_modulus(), rho = material_.density;
    FullMatrix<double> cell_mass(n, n), cell_stiffness(n, n), cell_added_mass(n, n);
    std::vector<SymmetricTensor<2, 3>> strain(n);
    std::vector<Tensor<1, 3>> value(n);
    std::vector<types::global_dof_index> dof_indices(n);

    // Adds weight * phi_i . phi_j over a boundary face to @p matrix.
    const auto add_face_term = [&](FullMatrix<double> &matrix, const double weight) {
      for (unsigned int q = 0; q < face_quadrature.size(); ++q)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            matrix(i, j) += weight * (face_values[displacement].value(i, q) *
                                      face_values[displacement].value(j, q)) * face_values.JxW(q);
    };

    // The water's areal mass density * r |n_h| / 2 on the horizontal components, below the waterline.
    const auto add_water_term = [&](const double density) {
      for (unsigned int q = 0; q < face_quadrature.size(); ++q)
        {
          const Point<3>     &x = face_values.quadrature_point(q);
          const Tensor<1, 3> &normal = face_values.normal_vector(q);
          if (x[2] >= supports.waterline)
            continue;
          const double r = std::hypot(x[0] - supports.axis[0], x[1] - supports.axis[1]);
          const double areal_mass = density * r * std::hypot(normal[0], normal[1]) / 2.0;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              {
                const Tensor<1, 3> a = face_values[displacement].value(i, q), b = face_values[displacement].value(j, q);
                cell_added_mass(i, j) += areal_mass * (a[0] * b[0] + a[1] * b[1]) * face_values.JxW(q);
              }
        }
    };

    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell_mass = 0.0, cell_stiffness = 0.0, cell_added_mass = 0.0;
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            for (unsigned int i = 0; i < n; ++i)
              {
                strain[i] = fe_values[displacement].symmetric_gradient(i, q);
                value[i]  = fe_values[displacement].value(i, q);
              }
            const double dx = fe_values.JxW(q);
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j <= i; ++j)
                {
                  cell_stiffness(i, j) += (2.0 * mu * (strain[i] * strain[j]) +
                                           lambda * trace(strain[i]) * trace(strain[j])) * dx;
                  cell_mass(i, j) += rho * (value[i] * value[j]) * dx;
                }
          }
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < i; ++j)
            cell_stiffness(j, i) = cell_stiffness(i, j), cell_mass(j, i) = cell_mass(i, j);
        for (const unsigned int f : cell->face_indices())
          {
            const bool springs = on(cell->face(f), supports.springs), mass = on(cell->face(f), supports.mass_boundary);
            const auto water = std::find_if(supports.added_mass.begin(), supports.added_mass.end(),
                                            [&](const AddedMass &a) { return on(cell->face(f), a.boundary); });
            const bool wetted = water != supports.added_mass.end() && water->density > 0.0;
            if (!springs && !mass && !wetted)
              continue;
            face_values.reinit(cell, f);
            if (springs)
              add_face_term(cell_stiffness, supports.spring_stiffness);
            if (mass)
              add_face_term(cell_mass, surface_density);
            if (wetted)
              add_water_term(water->density);
          }
        cell->get_dof_indices(dof_indices);
        if (has_added_mass_)
          {
            cell_mass.add(1.0, cell_added_mass);
            constraints_.distribute_local_to_global(cell_added_mass, dof_indices, added_mass_);
          }
        constraints_.distribute_local_to_global(cell_mass, dof_indices, mass_);
        constraints_.distribute_local_to_global(cell_stiffness, dof_indices, stiffness_);
      }
    mass_.compress(VectorOperation::add);
    stiffness_.compress(VectorOperation::add);
    if (has_added_mass_)
      added_mass_.compress(VectorOperation::add);
    for (types::global_dof_index i = 0; i < dof_handler_.n_dofs(); ++i)
      if (constraints_.is_constrained(i))
        {
          mass_.set(i, i, stiffness_.diag_element(i) / constrained_eigenvalue);
          if (has_added_mass_)
            added_mass_.set(i, i, 0.0);
        }
    mass_.compress(VectorOperation::insert);
    if (has_added_mass_)
      added_mass_.compress(VectorOperation::insert);
  }

  SurfaceInterpolation
  ElasticModel::interpolation(const std::vector<SurfacePoint> &points) const
  {
    std::vector<DoFHandler<3>::active_cell_iterator> cells;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      cells.push_back(cell);
    SurfaceInterpolation p;
    std::vector<types::global_dof_index> dof_indices(fe_.n_dofs_per_cell());
    const FiniteElement<3> &scalar = fe_.base_element(0);
    for (const SurfacePoint &point : points)
      {
        cells.at(point.active_cell)->get_dof_indices(dof_indices);
        for (unsigned int node = 0; node < scalar.n_dofs_per_cell(); ++node)
          {
            const double value = scalar.shape_value(node, point.reference);
            if (std::abs(value) < 1e-14)
              continue;
            std::array<types::global_dof_index, 3> dofs;
            for (unsigned int c = 0; c < 3; ++c)
              dofs[c] = dof_indices[fe_.component_to_system_index(c, node)];
            p.node_dofs.push_back(dofs);
            p.values.push_back(value);
          }
        p.offsets.push_back(static_cast<std::uint32_t>(p.node_dofs.size()));
      }
    return p;
  }

  double
  ElasticModel::total_mass() const
  {
    const QGauss<3> quadrature(fe_.degree + 1);
    FEValues<3> fe_values(mapping_, fe_, quadrature, update_JxW_values);
    double volume = 0.0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      {
        fe_values.reinit(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          volume += fe_values.JxW(q);
      }
    return material_.density * volume + lumped_mass_;
  }

  void
  ElasticModel::write_vtu(const std::string &file, const FeVector &displacement, const FeVector &velocity) const
  {
    DataOut<3> data_out;
    data_out.attach_dof_handler(dof_handler_);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(displacement, std::vector<std::string>(3, "displacement"),
                             DataOut<3>::type_dof_data, vector);
    data_out.add_data_vector(velocity, std::vector<std::string>(3, "velocity"),
                             DataOut<3>::type_dof_data, vector);
    const VonMisesStress von_mises(material_);
    data_out.add_data_vector(displacement, von_mises);
    data_out.build_patches(mapping_, fe_.degree, DataOut<3>::curved_inner_cells);
    std::ofstream out(file);
    data_out.write_vtu(out);
  }

  void
  ElasticModel::write_modes(const std::string &file, const std::vector<FeVector> &shapes,
                            const std::vector<double> &frequencies_hz) const
  {
    DataOut<3> data_out;
    data_out.attach_dof_handler(dof_handler_);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
    for (std::size_t k = 0; k < shapes.size(); ++k)
      {
        char name[64];
        std::snprintf(name, sizeof(name), "mode_%zu_%.4gHz", k + 1, frequencies_hz[k]);
        data_out.add_data_vector(shapes[k], std::vector<std::string>(3, name), DataOut<3>::type_dof_data, vector);
      }
    data_out.build_patches(mapping_, fe_.degree, DataOut<3>::curved_inner_cells);
    std::ofstream out(file);
    data_out.write_vtu(out);
  }
} // namespace floe::structure
