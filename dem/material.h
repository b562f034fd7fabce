#pragma once
// Materials and the per-pair contact coefficients mixed from them (physics.md section 2).
// A scene names a few materials (the ice, the structure's steel, a test plate); the DEM keeps one
// small table of pair coefficients, computed once at set-up, so that the contact kernels read
// precomputed numbers and never mix moduli per contact.
#include <string>
#include <vector>

namespace floe::dem
{
  /// Elastic and inertial properties of a solid, in SI units.
  struct Material
  {
    std::string name = "ice";
    double      youngs_modulus = 1.0e8; ///< E [Pa], > 0
    double      poisson_ratio  = 0.3;   ///< nu [-], in (-1, 0.5)
    double      density        = 900.0; ///< rho [kg/m^3], > 0

    /// Throws InputError naming the parameter when a value is out of range.
    void check() const;

    /// Shear modulus G = E / (2 (1 + nu)) [Pa].
    double shear_modulus() const;
  };

  /// Interaction properties of a pair of materials: restitution, friction, rolling friction.
  struct InteractionProperties
  {
    double restitution      = 0.1; ///< e [-], in (0, 1]
    double friction         = 0.3; ///< mu [-], >= 0
    double rolling_friction = 0.0; ///< mu_r [-], >= 0; 0 switches rolling resistance off

    void check(const std::string &pair_name) const;
  };

  /// Hertz–Mindlin coefficients of one pair of materials (physics.md section 2):
  /// Y*, G*, friction, and the dashpot scales from the restitution's beta.
  struct HertzMindlinCoefficients
  {
    double effective_youngs_modulus = 0.0; ///< Y* [Pa]
    double effective_shear_modulus  = 0.0; ///< G* [Pa]
    double friction                 = 0.0; ///< mu [-]
    double rolling_friction         = 0.0; ///< mu_r [-]
    /// -2 sqrt(5/6) beta (>= 0) times sqrt(2 Y*) and sqrt(8 G*) [Pa^1/2]: with them the normal and
    /// tangential dashpots share one square root per contact (gamma = scale sqrt(sqrt(R* d) m*)).
    double normal_damping_scale     = 0.0;
    double tangential_damping_scale = 0.0;

    static HertzMindlinCoefficients mix(const Material              &a,
                                        const Material              &b,
                                        const InteractionProperties &interaction);
  };

  /// beta = ln(e) / sqrt(ln(e)^2 + pi^2) (physics.md section 2); beta <= 0.
  double restitution_damping_beta(double restitution);

  /// The table of pair coefficients between particle materials (indexed by material number).
  class MaterialTable
  {
  public:
    /// All pairs share @p interaction unless set_interaction() says otherwise.
    MaterialTable(std::vector<Material> materials, const InteractionProperties &interaction);

    void set_interaction(unsigned int a, unsigned int b, const InteractionProperties &interaction);

    unsigned int n_materials() const { return materials_.size(); }
    const Material &material(unsigned int m) const { return materials_.at(m); }

    const HertzMindlinCoefficients &
    pair(const unsigned int a, const unsigned int b) const
    {
      return pair_coefficients_[a * materials_.size() + b];
    }

    /// Whether some pair of particle materials has rolling resistance.
    bool has_rolling_friction() const;

    /// Coefficients of material @p a against a wall of material @p wall.
    HertzMindlinCoefficients with_wall(unsigned int                 a,
                                       const Material              &wall,
                                       const InteractionProperties &interaction) const;

  private:
    std::vector<Material>                 materials_;
    std::vector<HertzMindlinCoefficients> pair_coefficients_;
  };
} // namespace floe::dem
