#include "erosion/Finnie.hpp"

#include "erosion/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace erosion {

namespace {
constexpr double halfPi = 1.57079632679489661923;
}

double finnieF(double alpha, double mu)
{
    if (!(mu >= 0.0) || !std::isfinite(mu))
    {
        std::ostringstream os;
        os << "erosion: Finnie's model: friction coefficient mu = " << mu
           << " is not allowed; allowed range: 0 <= mu < inf (K = 1/mu)";
        throw Error(os.str());
    }
    if (!(alpha >= 0.0 && alpha <= halfPi))
    {
        std::ostringstream os;
        os << "erosion: Finnie's model: impact angle alpha = " << alpha
           << " rad is not allowed; allowed range: 0 <= alpha <= pi/2";
        throw Error(os.str());
    }
    const double s = std::sin(alpha);
    const double c = std::cos(alpha);
    // tan(alpha) <= K/7  <=>  7 mu sin(alpha) <= cos(alpha)  (no tan(pi/2), no 1/mu)
    if (7.0*mu*s <= c)
    {
        return 2.0*mu*(std::sin(2.0*alpha) - 7.0*mu*s*s);
    }
    return 2.0/7.0*c*c;
}

double impactAngle(const Eigen::Vector3d& vRel, const Eigen::Vector3d& n)
{
    const double speed = vRel.norm();
    if (!(speed > 0.0))
    {
        return 0.0;
    }
    const double vIn = -vRel.dot(n);   // approach speed along the normal
    if (!(vIn > 0.0))
    {
        return 0.0;
    }
    return std::asin(std::min(1.0, vIn/speed));
}

double finnieEnergy(double mass, double speed, double alpha, double mu)
{
    return 0.25*(0.5*mass*speed*speed)*finnieF(alpha, mu);
}

double finnieEnergy
(
    double mass, const Eigen::Vector3d& vRel, const Eigen::Vector3d& n, double mu
)
{
    return finnieEnergy(mass, vRel.norm(), impactAngle(vRel, n), mu);
}

} // namespace erosion
