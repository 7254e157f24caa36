// Contact mechanics of doc/physics.md section 1: every formula lives here, once.
//   1.1 effective properties            -> effectiveRadius/Mass/Modulus/ShearModulus
//   1.2 Hertz-Mindlin no-slip (default) -> NormalLaw::HertzMindlin in contactForce()
//   1.3 linear spring-dashpot           -> NormalLaw::LinearSpringDashpot
//   1.4 rolling resistance (model A)    -> rollingTorque()
//   Hertz impact theory (doc/physics.md section 5, used by the time-step rules and the tests)
// The functions are inline and branch on small enums, so that the engine's flat
// contact loops call no virtual function per contact.
#pragma once

#include "dem/WallContact.hpp" // Vec3

#include <Eigen/Geometry>  // cross products

#include <cmath>
#include <cstdint>

namespace dem {

//- Normal (and matching tangential) law of a material pair.
enum class NormalLaw : std::uint8_t
{
    HertzMindlin,        //!< physics 1.2 (default)
    LinearSpringDashpot  //!< physics 1.3
};

//- Rolling resistance of a material pair (off unless asked for).
enum class RollingLaw : std::uint8_t
{
    None,
    ConstantTorque       //!< physics 1.4, Ai et al. (2011) model A
};

namespace contact {

constexpr double pi = 3.14159265358979323846;

// ---------------------------------------------------------------- physics 1.1 --

//- 1/R* = 1/R_i + 1/R_j. A wall is passed as rj <= 0 (infinite radius).
inline double effectiveRadius(double ri, double rj)
{
    return rj > 0 ? ri*rj/(ri + rj) : ri;
}

//- m* = m_i m_j/(m_i + m_j). A wall is passed as mj <= 0 (infinite mass).
inline double effectiveMass(double mi, double mj)
{
    return mj > 0 ? mi*mj/(mi + mj) : mi;
}

//- 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
inline double effectiveModulus(double Ei, double nui, double Ej, double nuj)
{
    return 1.0/((1 - nui*nui)/Ei + (1 - nuj*nuj)/Ej);
}

//- 1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j
inline double effectiveShearModulus(double Ei, double nui, double Ej, double nuj)
{
    return 1.0/(2*(2 - nui)*(1 + nui)/Ei + 2*(2 - nuj)*(1 + nuj)/Ej);
}

//- beta = ln(e)/sqrt(ln(e)^2 + pi^2)  (<= 0; 0 for e = 1)
inline double betaFromRestitution(double e)
{
    const double l = std::log(e);
    return l/std::sqrt(l*l + pi*pi);
}

// ------------------------------------------------ coefficients of one pair --

//- Everything the contact loop needs for one material pair, derived once from
//  the materials and the pair properties (see MaterialTable).
struct PairCoefficients
{
    NormalLaw normal = NormalLaw::HertzMindlin;
    RollingLaw rolling = RollingLaw::None;

    double mu = 0;          //!< sliding friction
    double muR = 0;         //!< rolling friction

    // Hertz-Mindlin (physics 1.2)
    double Estar = 0;       //!< E*
    double Gstar = 0;       //!< G*
    double twoEstar = 0;    //!< S_n = 2 E* sqrt(R* delta)
    double stOverSn = 0;    //!< S_t/S_n = 4 G*/E*
    double dampN = 0;       //!< 2 sqrt(5/6)|beta|: F_n^d = dampN sqrt(S_n m*)|v_n|
    double dampT = 0;       //!< 2 sqrt(5/6)|beta| sqrt(S_t/S_n)

    // linear spring-dashpot (physics 1.3)
    double kn = 0;          //!< normal stiffness [N/m]
    double kt = 0;          //!< tangential stiffness [N/m]
    double etaN = 0;        //!< eta_n = etaN sqrt(m*)
    double etaT = 0;        //!< eta_t = etaT sqrt(m*)
};

//- Fill the Hertz-Mindlin and linear coefficients (physics 1.2, 1.3).
//  ktOverKn: linear tangential/normal stiffness ratio (2/7 by default).
inline PairCoefficients makePairCoefficients
(
    double Ei, double nui, double Ej, double nuj,
    double e, double mu, double muR,
    NormalLaw normal, RollingLaw rolling,
    double kn, double ktOverKn
)
{
    PairCoefficients c;
    c.normal = normal;
    c.rolling = rolling;
    c.mu = mu;
    c.muR = muR;
    c.Estar = effectiveModulus(Ei, nui, Ej, nuj);
    c.Gstar = effectiveShearModulus(Ei, nui, Ej, nuj);
    c.twoEstar = 2*c.Estar;
    c.stOverSn = 4*c.Gstar/c.Estar;
    const double beta = betaFromRestitution(e);
    c.dampN = 2*std::sqrt(5.0/6.0)*std::abs(beta);
    c.dampT = c.dampN*std::sqrt(c.stOverSn);
    c.kn = kn;
    c.kt = ktOverKn*kn;
    // eta_n = -2 ln(e) sqrt(m* k_n)/sqrt(pi^2 + ln(e)^2) = 2|beta| sqrt(m* k_n);
    // the tangential dashpot uses the same damping ratio with k_t.
    c.etaN = 2*std::abs(beta)*std::sqrt(c.kn);
    c.etaT = 2*std::abs(beta)*std::sqrt(c.kt);
    return c;
}

// ------------------------------------------------------ the contact force --

//- Result of one contact evaluation, acting on body i.
struct ContactForce
{
    double fn;   //!< normal force along n (> 0 repulsive, < 0 attractive damping)
    Vec3 ft;     //!< tangential force
};

//- Rotate a tangential displacement into the tangent plane of normal n keeping
//  its length (physics 1.2: "rotated into the current tangent plane every step").
//  With s = xi.n and q = s^2/|xi|^2 (the squared sine of the tilt of the plane
//  since the last step, tiny in practice) the length factor 1/sqrt(1 - q) is
//  evaluated by its series to O(q^3) when q < 1e-4 (error < 1e-12).
template<class V>
inline void rotateIntoPlane(V& xi, const Vec3& n)
{
    const double s = xi.dot(n);
    if (s == 0) return;
    const double x2 = xi.squaredNorm();
    const double q = s*s/x2;
    xi -= s*n;
    if (q < 1e-4)
        xi *= 1 + q*(0.5 + 0.375*q);
    else if (q < 1)
        xi *= 1/std::sqrt(1 - q);
}

//- Normal + tangential force of one contact (physics 1.2 or 1.3).
//  n: unit normal towards body i; delta > 0: overlap; vrel: contact-point velocity
//  of i relative to j; xi: tangential displacement (in/out), advanced by
//  vt*dtHistory; rStar, mStar: effective radius and mass.
inline ContactForce contactForce
(
    const PairCoefficients& c,
    double delta, double rStar, double mStar,
    const Vec3& n, const Vec3& vrel, double dtHistory,
    Vec3& xi
)
{
    const double vn = vrel.dot(n);
    const Vec3 vt = vrel - vn*n;

    double fnElastic, etaN, st, etaT;
    if (c.normal == NormalLaw::HertzMindlin)
    {
        // S_n = 2 E* sqrt(R* delta); F_n = 4/3 E* sqrt(R*) delta^3/2 = 2/3 S_n delta
        const double sn = c.twoEstar*std::sqrt(rStar*delta);
        fnElastic = (2.0/3.0)*sn*delta;
        const double root = std::sqrt(sn*mStar);
        etaN = c.dampN*root;           // 2 sqrt(5/6)|beta| sqrt(S_n m*)
        st = c.stOverSn*sn;            // S_t = 8 G* sqrt(R* delta)
        etaT = c.dampT*root;           // 2 sqrt(5/6)|beta| sqrt(S_t m*)
    }
    else
    {
        const double root = std::sqrt(mStar);
        fnElastic = c.kn*delta;
        etaN = c.etaN*root;
        st = c.kt;
        etaT = c.etaT*root;
    }

    ContactForce out;
    // Damping opposes the normal relative motion: repulsive while approaching
    // (vn < 0), attractive while separating. No clamp (physics 1.2).
    out.fn = fnElastic - etaN*vn;

    // Tangential spring + dashpot with Coulomb limit.
    rotateIntoPlane(xi, n);
    xi += dtHistory*vt;
    out.ft = -st*xi - etaT*vt;
    const double limit = c.mu*std::abs(out.fn);
    const double ft2 = out.ft.squaredNorm();
    if (ft2 > limit*limit)
    {
        // Sliding: |F_t| = mu |F_n|, and xi is rescaled so that the spring alone
        // carries that force.
        out.ft *= limit/std::sqrt(ft2);
        xi = (-1.0/st)*out.ft;
    }
    return out;
}

// ----------------------------------------------------------------- physics 1.4 --

//- Constant directional rolling torque on i: M_r = -mu_r R* |F_n| w_rel/|w_rel|,
//  w_rel = w_i - w_j. The torque is limited so that within one step it cannot
//  reverse w_rel (invISum = 1/I_i + 1/I_j), which removes the sign flip-flop of
//  model A at rest.
inline Vec3 rollingTorque
(
    double muR, double rStar, double fn, const Vec3& wRel, double dt, double invISum
)
{
    const double w = wRel.norm();
    if (w == 0) return Vec3::Zero();
    double m = muR*rStar*std::abs(fn);
    const double stop = w/(dt*invISum);
    if (m > stop) m = stop;
    return (-m/w)*wRel;
}

// ---------------------------------------------------- Hertz impact theory --

//- Maximum overlap of an elastic Hertz impact at relative normal speed v:
//  delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5)
inline double hertzMaxOverlap(double mStar, double rStar, double Estar, double v)
{
    return std::pow(15*mStar*v*v/(16*Estar*std::sqrt(rStar)), 0.4);
}

//- Peak force: F_max = 4/3 E* sqrt(R*) delta_max^(3/2)
inline double hertzPeakForce(double mStar, double rStar, double Estar, double v)
{
    const double d = hertzMaxOverlap(mStar, rStar, Estar, v);
    return 4.0/3.0*Estar*std::sqrt(rStar)*d*std::sqrt(d);
}

//- Contact duration (physics 1.6): t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)
inline double hertzContactTime(double mStar, double rStar, double Estar, double v)
{
    return 2.868*std::pow(mStar*mStar/(rStar*Estar*Estar*v), 0.2);
}

//- Contact duration of the linear spring-dashpot: pi/omega_d,
//  omega_d = sqrt(k_n/m*) sqrt(1 - beta^2).
inline double linearContactTime(double mStar, double kn, double e)
{
    const double b = betaFromRestitution(e);
    return pi/(std::sqrt(kn/mStar)*std::sqrt(1 - b*b));
}

//- Rayleigh time (physics 1.6): T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766),
//  G = E/(2(1 + nu)).
inline double rayleighTime(double R, double rho, double E, double nu)
{
    const double G = E/(2*(1 + nu));
    return pi*R*std::sqrt(rho/G)/(0.1631*nu + 0.8766);
}

} // namespace contact
} // namespace dem
