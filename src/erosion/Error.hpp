// Errors of the erosion models: bad input values, unknown patch names, mismatched
// layouts, unreadable state files. The message names the offending value and what
// would have been allowed.
#pragma once

#include <stdexcept>
#include <string>

namespace erosion {

class Error : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

} // namespace erosion
