// Wall material data used by the erosion models.
#pragma once

#include <string>

namespace erosion {

struct WallMaterial
{
    //- Name, used in error messages only.
    std::string name;

    //- Plastic flow pressure p of the wall material [Pa] (about 1-5 x Vickers
    //  hardness). Must be > 0.
    double flowPressure = 0.0;

    //- SIEM conversion factor lambda: W_SIEM = lambda E_s / p. Must be >= 0.
    double lambda = 0.25;

    //- Wall density [kg/m^3], converts a depth rate into a mass rate per area.
    //  Must be > 0.
    double density = 0.0;

    //- Throws erosion::Error naming the material, the value and the allowed range.
    void validate() const;
};

} // namespace erosion
