#pragma once
// The structure's input errors: a structural parameter outside its valid range, or a structure
// that cannot be built as asked. The structure raises these itself (it includes nothing from the
// DEM), with a message that names the parameter, the value, its unit and the valid range, so that
// a bad scene stops before anything runs.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace floe::structure
{
  /// What the user asked of the structure that it cannot be.
  class ParameterError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The valid values of a parameter: an interval whose ends are each included or not.
  struct ValidRange
  {
    double lower          = -HUGE_VAL;
    bool   lower_included = false;
    double upper          = HUGE_VAL;
    bool   upper_included = false;

    static ValidRange open(double a, double b) { return {a, false, b, false}; }               ///< (a, b)
    static ValidRange closed(double a, double b) { return {a, true, b, true}; }               ///< [a, b]
    static ValidRange closed_open(double a, double b) { return {a, true, b, false}; }         ///< [a, b)
    static ValidRange open_closed(double a, double b) { return {a, false, b, true}; }         ///< (a, b]
    static ValidRange positive() { return open(0.0, HUGE_VAL); }                              ///< (0, inf)
    static ValidRange non_negative() { return closed_open(0.0, HUGE_VAL); }                   ///< [0, inf)

    bool
    contains(const double x) const
    {
      return (lower_included ? x >= lower : x > lower) && (upper_included ? x <= upper : x < upper);
    }
  };

  /// Throws ParameterError "parameter 'name' = value unit is outside the valid range [a, b)"
  /// unless @p range contains @p value.
  inline void
  check_parameter(const std::string &name, const double value, const std::string &unit, const ValidRange &range)
  {
    if (range.contains(value))
      return;
    std::ostringstream text;
    text << "parameter '" << name << "' = " << value << (unit.empty() ? "" : " " + unit)
         << " is outside the valid range " << (range.lower_included ? '[' : '(') << range.lower << ", "
         << range.upper << (range.upper_included ? ']' : ')');
    throw ParameterError(text.str());
  }
} // namespace floe::structure
