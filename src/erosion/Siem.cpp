#include "erosion/Siem.hpp"

namespace erosion {

bool rigidGrossSliding(double vn, double vt, double mu, double e)
{
    return vt >= 3.5*mu*(1.0 + e)*vn;
}

double rigidShearEnergy(double mass, double vn, double vt, double mu, double e)
{
    if (rigidGrossSliding(vn, vt, mu, e))
    {
        const double jt = mu*(1.0 + e)*vn;          // tangential impulse / m
        return mass*jt*(vt - 1.75*jt);
    }
    return mass*vt*vt/7.0;
}

} // namespace erosion
