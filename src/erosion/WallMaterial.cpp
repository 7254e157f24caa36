#include "erosion/WallMaterial.hpp"

#include "erosion/Error.hpp"

#include <cmath>
#include <sstream>

namespace erosion {

namespace {

[[noreturn]] void fail
(
    const std::string& material, const char* what, double value, const char* range
)
{
    std::ostringstream os;
    os.precision(17);
    os << "erosion: wall material '" << material << "': " << what << " = " << value
       << " is not allowed; allowed range: " << range;
    throw Error(os.str());
}

} // namespace

void WallMaterial::validate() const
{
    if (!(std::isfinite(flowPressure) && flowPressure > 0.0))
    {
        fail(name, "plastic flow pressure p [Pa]", flowPressure, "0 < p < inf");
    }
    if (!(std::isfinite(lambda) && lambda >= 0.0))
    {
        fail(name, "lambda", lambda, "0 <= lambda < inf (default 0.25)");
    }
    if (!(std::isfinite(density) && density > 0.0))
    {
        fail(name, "density [kg/m^3]", density, "0 < density < inf");
    }
}

} // namespace erosion
