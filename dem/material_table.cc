#include "dem/material_table.h"

#include "dem/input_error.h"

namespace floe::dem
{
  MaterialTable::MaterialTable(std::vector<Material>        materials,
                               const InteractionProperties &interaction,
                               const ContactLaw            &law)
    : materials_(std::move(materials))
  {
    if (materials_.empty())
      throw InputError("the scene defines no particle material");
    if (materials_.size() > 255)
      throw InputError("the scene defines " + std::to_string(materials_.size()) +
                       " particle materials; at most 255 are supported");
    for (const Material &m : materials_)
      m.check();
    std::visit([](const auto &chosen) { chosen.check(); }, law);
    pairs_ = make_contact_table(law, materials_.size(), materials_.size(),
                                [&](const auto &chosen, const std::size_t a, const std::size_t b) {
                                  interaction.check(materials_[a].name + "-" + materials_[b].name);
                                  return chosen.coefficients(materials_[a], materials_[b],
                                                             interaction);
                                });
  }

  void
  MaterialTable::set_interaction(const unsigned int a, const unsigned int b, const InteractionProperties &interaction)
  {
    interaction.check(materials_.at(a).name + "-" + materials_.at(b).name);
    std::visit(
      [&](auto &table) {
        const auto c = table.law.coefficients(materials_[a], materials_[b], interaction);
        table.entries[a * materials_.size() + b] = c;
        table.entries[b * materials_.size() + a] = c;
      },
      pairs_);
  }

  std::string
  MaterialTable::contact_law() const
  {
    return std::visit([](const auto &table) { return std::string(table.law.keyword); }, pairs_);
  }

  bool
  MaterialTable::has_rolling_friction() const
  {
    return std::visit([](const auto &table) { return table.has_rolling_friction(); }, pairs_);
  }

  ContactTable
  MaterialTable::with_wall(const Material &wall, const InteractionProperties &interaction) const
  {
    const ContactLaw law =
      std::visit([](const auto &table) { return ContactLaw(table.law); }, pairs_);
    return make_contact_table(law, materials_.size(), 1,
                              [&](const auto &chosen, const std::size_t a, std::size_t) {
                                wall.check();
                                interaction.check(materials_[a].name + "-" + wall.name);
                                return chosen.coefficients(materials_[a], wall, interaction);
                              });
  }
} // namespace floe::dem
