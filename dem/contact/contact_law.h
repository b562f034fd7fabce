#pragma once
// The contact laws of the DEM and how a scene picks one (physics.md section 2). A law is a small
// struct: its keyword, its per-pair Coefficients, coefficients() mixing them from two materials,
// an operator() giving the force of one contact, contact_time() for the time step and
// normal_energy() for the energy account (hertz_mindlin.h is the model). The set of laws is the
// variant ContactLaw; a scene picks one at set-up (parse_contact_law()), the MaterialTable and
// each wall mix that law's coefficients into a LawTable, and every kernel visits its table once
// per step into code compiled for that law: no virtual call and no branch on the law per contact.
// A new law is one header, one alternative of ContactLaw and one test file.
#include "dem/contact/hertz_mindlin.h"
#include "dem/contact/hooke.h"

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace floe::dem
{
  /// The contact laws a scene may choose; the first is the default.
  using ContactLaw = std::variant<HertzMindlin, Hooke>;

  /// The law of keyword @p keyword ("hertz" | "hooke"), with its parameters at their defaults.
  /// Throws InputError naming the parameter 'contact law', the value and the valid values.
  ContactLaw parse_contact_law(const std::string &keyword);

  /// The coefficients of one law for a set of pairs, with the law: what a contact kernel
  /// receives once per step. Entry (a, b) is particle material a against b: another particle
  /// material (the MaterialTable's square table) or the wall (a wall's table, one column).
  template <class Law>
  struct LawTable
  {
    using Coefficients = typename Law::Coefficients;

    Law                       law;
    std::size_t               n_columns = 0;
    std::vector<Coefficients> entries; ///< row by row

    const Coefficients &
    operator()(const std::size_t a, const std::size_t b) const
    {
      return entries[a * n_columns + b];
    }

    /// Whether some entry has rolling resistance.
    bool
    has_rolling_friction() const
    {
      for (const Coefficients &c : entries)
        if (c.rolling_friction > 0.0)
          return true;
      return false;
    }
  };

  template <class Laws>
  struct LawTables;
  template <class... Laws>
  struct LawTables<std::variant<Laws...>>
  {
    using type = std::variant<LawTable<Laws>...>;
  };
  /// The table of whichever law a scene chose.
  using ContactTable = typename LawTables<ContactLaw>::type;

  /// The table of @p law with @p n_rows x @p n_columns entries, entry (a, b) from
  /// @p coefficients(law, a, b), a callable that mixes them with the law's coefficients().
  template <class Mix>
  ContactTable
  make_contact_table(const ContactLaw &law, const std::size_t n_rows, const std::size_t n_columns,
                     const Mix &coefficients)
  {
    return std::visit(
      [&](const auto &chosen) -> ContactTable {
        LawTable<std::decay_t<decltype(chosen)>> table{chosen, n_columns, {}};
        table.entries.reserve(n_rows * n_columns);
        for (std::size_t a = 0; a < n_rows; ++a)
          for (std::size_t b = 0; b < n_columns; ++b)
            table.entries.push_back(coefficients(chosen, a, b));
        return table;
      },
      law);
  }
} // namespace floe::dem
