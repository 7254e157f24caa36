// Errors of the DEM engine: bad input, unstable time step, numerical trouble.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace dem {

//- Every failure the engine reports is a dem::Error with a message that names the
//  quantity, its value, the allowed range or limit, and what to change.
class Error : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

namespace detail {

//- Build a message from stream-able parts: fail("E = ", E, " must be > 0").
template<class... Parts>
[[noreturn]] inline void fail(const Parts&... parts)
{
    std::ostringstream os;
    os.precision(6);
    os << "dem: ";
    (os << ... << parts);
    throw Error(os.str());
}

} // namespace detail
} // namespace dem
