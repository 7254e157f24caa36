// Volume, mass and inertia of a homogeneous sphere: one place for the formulas
// that the engine evaluates in its particle set-up and its hot loops (inline,
// constexpr).
#pragma once

#include "dem/ContactLaws.hpp"  // contact::pi

namespace dem {

struct Sphere
{
    //- V = 4/3 pi r^3
    static constexpr double volume(double r)
    {
        return 4.0/3.0*contact::pi*r*r*r;
    }
    //- m = rho 4/3 pi r^3, evaluated from the left as the engine always has
    //  (rho*4/3*pi*r*r*r), so that states and restarts stay bit for bit.
    static constexpr double mass(double rho, double r)
    {
        return rho*4.0/3.0*contact::pi*r*r*r;
    }
    //- 1/I = 1/(2/5 m r^2) = 2.5 (1/m)/r^2
    static constexpr double invInertia(double invMass, double r)
    {
        return 2.5*invMass/(r*r);
    }
};

} // namespace dem
