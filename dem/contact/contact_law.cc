#include "dem/contact/contact_law.h"

#include "dem/input_error.h"

namespace floe::dem
{
  namespace
  {
    /// The alternative of ContactLaw whose keyword is @p keyword, tried in the variant's order.
    template <std::size_t k = 0>
    ContactLaw
    law_of_keyword(const std::string &keyword, std::string &valid)
    {
      if constexpr (k == std::variant_size_v<ContactLaw>)
        throw InputError("parameter 'contact law' = '" + keyword + "' is not a contact law; " +
                         "valid values: " + valid);
      else
        {
          using Law = std::variant_alternative_t<k, ContactLaw>;
          if (keyword == Law::keyword)
            return Law();
          valid += std::string(k == 0 ? "" : " | ") + Law::keyword;
          return law_of_keyword<k + 1>(keyword, valid);
        }
    }
  } // namespace

  ContactLaw
  parse_contact_law(const std::string &keyword)
  {
    std::string valid;
    return law_of_keyword(keyword, valid);
  }

} // namespace floe::dem
