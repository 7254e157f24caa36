// Turbulent dispersion of the particles by a discrete random walk, the eddy
// interaction model (physics 4.5), plain C++17.
//
// A RANS carrier gives the particles its mean velocity U only. The model adds
// a fluctuation u' that the particle sees for the life of an eddy:
//     u'_i = sigma N_i,   sigma = sqrt(2 k/3),   N_i independent N(0, 1),
// so that (u'^2)/2 has the mean k (|N| is at most maxNormal), and an eddy
// lives
//     T_e = min(k/epsilon, c_ps k^(3/2)/(epsilon |U + u' - v|)),   c_ps = 0.16432,
// the eddy's own time or the time the particle takes to cross it (the form
// of OpenFOAM's StochasticDispersionRAS; its u' is sigma |N| times a random
// unit vector, whose energy is k/3, not k). T_e is evaluated at the start of
// each of the particle's steps with the eddy it sees; when the eddy's age
// has reached it, a new u' is drawn and the age starts at 0. So an eddy
// outlives T_e by less than one of the particle's steps.
//
// The random numbers are a function of (seed, particle id, the step the eddy
// starts in) alone, a counter-based generator (the splitmix64 finaliser), not
// a sequence: a particle draws the same numbers whatever processor holds it,
// in whatever order the particles are visited, and after a restart.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace fluid {
namespace dispersion {

//- The crossing-trajectory constant of the eddy lifetime (OpenFOAM's)
constexpr double cps = 0.16432;

//- The age of an eddy that never was: the particle's first step draws one
constexpr double noEddy = 1e300;

//- The longest normal vector (N_1, N_2, N_3): a longer one is shortened to
//  this length, so that |u'| <= 5 sigma bounds the speed a particle is
//  driven to (the multirate speed bound, physics 1.7). It changes one eddy
//  in 65000 (the chi distribution of 3 degrees of freedom beyond 5: 1.5e-5)
//  and the variance by 1.1e-5 relative.
constexpr double maxNormal = 5;

//- A particle's eddy: the fluctuation it sees [m/s] and its age [s]
struct Eddy
{
    std::array<double, 3> u{{0, 0, 0}};
    double age = noEddy;
};

//- The splitmix64 finaliser: a bijection of 64-bit words whose every output
//  bit depends on every input bit
inline std::uint64_t mix(std::uint64_t z)
{
    z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

//- The key of particle id's draw in the step (stepIndex, subStep) of a run
//  with this seed
inline std::uint64_t drawKey
(
    std::uint64_t seed,
    std::int64_t id,
    std::uint64_t stepIndex,
    std::uint64_t subStep
)
{
    std::uint64_t z = mix(seed + 0x9e3779b97f4a7c15ULL);
    z = mix(z ^ static_cast<std::uint64_t>(id));
    z = mix(z ^ stepIndex);
    return mix(z ^ (subStep + 0x632be59bd9b4e019ULL));
}

//- The n-th uniform number of a key, in (0, 1) (53 bits, never 0 nor 1)
inline double uniform(std::uint64_t key, unsigned n)
{
    const std::uint64_t z = mix(key + (n + 1)*0x9e3779b97f4a7c15ULL);
    return (static_cast<double>(z >> 11) + 0.5)*(1.0/9007199254740992.0);
}

//- Three independent standard normal numbers of a key (Box-Muller)
inline std::array<double, 3> normals(std::uint64_t key)
{
    constexpr double twoPi = 6.283185307179586476925;
    const double r1 = std::sqrt(-2*std::log(uniform(key, 0)));
    const double r2 = std::sqrt(-2*std::log(uniform(key, 2)));
    const double a1 = twoPi*uniform(key, 1), a2 = twoPi*uniform(key, 3);
    return {{r1*std::cos(a1), r1*std::sin(a1), r2*std::cos(a2)}};
}

//- The rms of each component of u' [m/s]: sqrt(2k/3), k [m2/s2]
inline double sigma(double k)
{
    return k > 0 ? std::sqrt(2*k/3) : 0;
}

//- The eddy lifetime T_e [s] at k [m2/s2], epsilon [m2/s3] and the slip
//  |U + u' - v| [m/s] (0 where k or epsilon is not positive: no turbulence)
inline double eddyLifetime(double k, double epsilon, double slip)
{
    if (!(k > 0) || !(epsilon > 0))
    {
        return 0;
    }
    const double own = k/epsilon;
    const double crossing = slip > 0 ? cps*k*std::sqrt(k)/(epsilon*slip) : own;
    return crossing < own ? crossing : own;
}

//- Whether an eddy of this age has lived its lifetime (within the round-off
//  of its age, a sum of steps)
inline bool expired(double age, double lifetime)
{
    return age >= lifetime*(1 - 1e-9);
}

//- At the start of a particle's step: a new fluctuation (age 0) from key at
//  k when its eddy of lifetime T_e has expired. Returns whether it drew.
inline bool renew(Eddy& e, double lifetime, double k, std::uint64_t key)
{
    if (!expired(e.age, lifetime))
    {
        return false;
    }
    const std::array<double, 3> n = normals(key);
    const double length = std::sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2]);
    const double s = sigma(k)*(length > maxNormal ? maxNormal/length : 1.0);
    e.u = {{s*n[0], s*n[1], s*n[2]}};
    e.age = 0;
    return true;
}

//- The mean square displacement per direction [m2] of fluid tracers after a
//  time t in eddies of one fixed lifetime T, all begun at t = 0 (a new
//  independent velocity of variance sigma^2 every T):
//  sigma^2 T^2 (n + f^2), t = (n + f) T, 0 <= f < 1
inline double fixedEddySpread(double t, double sigma, double T)
{
    const double n = std::floor(t/T);
    const double f = t/T - n;
    return sigma*sigma*T*T*(n + f*f);
}

//- Taylor's (1921) mean square displacement per direction [m2] of a
//  stationary velocity of variance sigma^2 with the exponential
//  autocorrelation of Lagrangian time scale TL:
//  2 sigma^2 TL (t - TL (1 - exp(-t/TL)))
inline double taylorSpread(double t, double sigma, double TL)
{
    return 2*sigma*sigma*TL*(t + TL*std::expm1(-t/TL));
}

} // namespace dispersion
} // namespace fluid
