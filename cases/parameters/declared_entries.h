#pragma once
// The entries and sections a ParameterHandler declares, as "section/subsection/key" paths, and
// the nearest of them to a path that is not declared: what lets the scene reader refuse a
// misspelt key or section with the name the user meant, as a compiler suggests an identifier;
// and each entry's valid values, so that a value outside them is refused in the user's words
// rather than in deal.II's pattern syntax.
#include <map>
#include <set>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace floe::cases
{
  class DeclaredEntries
  {
  public:
    /// Every entry and section that @p prm declares now.
    explicit DeclaredEntries(const dealii::ParameterHandler &prm);

    bool has_entry(const std::string &path) const;
    bool has_section(const std::string &path) const;

    /// The declared entry (or, with @p section, the section) whose path is nearest to @p path in
    /// edit distance, ignoring case; ties go to the first in alphabetical order.
    std::string nearest_entry(const std::string &path) const;
    std::string nearest_section(const std::string &path) const;

    /// Empty where @p value is valid for the declared entry @p path; otherwise why not, naming
    /// the entry, the value and the values it takes ("'Ice/drift speed' = 'abc' is not valid:
    /// it takes a number >= 0").
    std::string refusal(const std::string &path, const std::string &value) const;

  private:
    std::map<std::string, std::string> patterns_; ///< every entry's path -> deal.II's pattern description
    std::set<std::string>              sections_;
  };

  /// deal.II's description of a pattern in words: "[Double 0...MAX_DOUBLE (inclusive)]" is "a
  /// number >= 0", "[Selection rigid|elastic|modal ]" "one of rigid, elastic, modal"; a pattern
  /// it does not know is given as deal.II writes it.
  std::string pattern_in_words(const std::string &description);

  /// @p text without the spaces, tabs and carriage returns at its two ends.
  std::string trimmed(const std::string &text);

  /// "section/subsection/key" with the spaces around each part and around the slashes removed,
  /// as a .prm file's "set key = value" is read: "Ice / drift speed " is "Ice/drift speed".
  std::string normalized_path(const std::string &path);
} // namespace floe::cases
