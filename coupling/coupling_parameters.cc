#include "coupling/coupling_parameters.h"

namespace floe::coupling
{
  std::string
  to_string(const Exchange exchange)
  {
    return exchange == Exchange::implicit ? "implicit" : "explicit";
  }

  Exchange
  exchange_from_string(const std::string &name)
  {
    if (name == "explicit")
      return Exchange::explicit_staggered;
    if (name == "implicit")
      return Exchange::implicit;
    throw dem::InputError("parameter 'Coupling/exchange' = '" + name + "' is neither 'explicit' nor 'implicit'");
  }
} // namespace floe::coupling
