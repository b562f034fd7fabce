#pragma once
// The table of contact coefficients between the particle materials of a scene (physics.md
// section 2), for the contact law the scene chose (dem/contact/contact_law.h). It is computed
// once at set-up, so that the contact kernels read precomputed numbers and never mix moduli per
// contact; the walls get their own one-column tables from it (with_wall()).
#include "dem/contact/contact_law.h"
#include "dem/material.h"

#include <string>
#include <vector>

namespace floe::dem
{
  /// The particle materials of a scene, the contact law, and the law's coefficients of every
  /// pair of them (indexed by material number).
  class MaterialTable
  {
  public:
    /// All pairs share @p interaction unless set_interaction() says otherwise; @p law is the
    /// contact law of every contact of the scene. Throws InputError naming the parameter when a
    /// material, the interaction or the law's parameters are out of range.
    MaterialTable(std::vector<Material>        materials,
                  const InteractionProperties &interaction,
                  const ContactLaw            &law = ContactLaw());

    void set_interaction(unsigned int a, unsigned int b, const InteractionProperties &interaction);

    unsigned int n_materials() const { return materials_.size(); }
    const Material &material(unsigned int m) const { return materials_.at(m); }

    /// The law and its coefficients of every pair of particle materials, entry (a, b).
    const ContactTable &pairs() const { return pairs_; }

    /// The keyword of the contact law ("hertz", "hooke").
    std::string contact_law() const;

    /// Whether some pair of particle materials has rolling resistance.
    bool has_rolling_friction() const;

    /// The law and its coefficients of every particle material against a wall of material
    /// @p wall with @p interaction: entry (a, 0) for particle material a.
    ContactTable with_wall(const Material &wall, const InteractionProperties &interaction) const;

  private:
    std::vector<Material> materials_;
    ContactTable          pairs_;
  };
} // namespace floe::dem
