// Parameter checks that name the offending key (validate() of every parameter struct uses them).
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dwa_social
{
namespace core
{
//! @throws std::invalid_argument "parameter '<name>' = <value> must be <rule>" unless ok (and finite).
inline void requireParam(bool ok, const std::string& name, double value, const std::string& rule)
{
  if (!ok || !std::isfinite(value))
  {
    std::ostringstream msg;
    msg << "parameter '" << name << "' = " << value << " must be " << rule;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace core
}  // namespace dwa_social
