// Shear impact energy model (SIEM, doc/physics.md section 3): the per-step shear impact power and
// the rigid-body reference values it is checked against. The bookkeeping over
// contacts and faces is in erosion/ErosionAccumulator.hpp.
// Tests: tests/unit/erosion/SiemTest.cpp (synthetic), SiemDemTest.cpp (DEM-driven).
#pragma once

#include <Eigen/Core>

namespace erosion {

// Time rule (used by ErosionAccumulator::observe). The record of DEM step j carries the
// tangential force F_j of that step and the contact-point velocity u_j the engine used
// with it; with velocity Verlet (the engine's scheme) u_j is the half-step velocity
// v_{j-1/2}, and the work the integrator lets F_j do is exactly
//     -F_j . v_j dt,   v_j = (v_{j-1/2} + v_{j+1/2}) / 2,
// so dE_s is accumulated in two halves: 1/2 dt P_s(F_j, u_j) at record j and
// 1/2 dt P_s(F_j, u_{j+1}) at record j+1 (the last force of a contact takes its own
// record's velocity for its second half; contact forces vanish there, overlap -> 0).
// For an engine that reports full-step velocities this is the trapezoid rule. Both are
// second order; the rectangle rule P_s(F_j, u_j) dt would overestimate E_s by
// 7/4 dt |F_t|^2 / m per step, about 0.6/N_c of E_s in the sliding range (3 % at 20
// steps per contact).

//- P_s = -F_t . v_s [W], v_s the tangential part (w.r.t. the unit normal n) of the
//  contact-point velocity of the particle relative to the wall, F_t the tangential
//  contact force on the particle. dE_s = P_s dt.
inline double shearImpactPower
(
    const Eigen::Vector3d& forceTangential,
    const Eigen::Vector3d& relVelocity,
    const Eigen::Vector3d& n
)
{
    const Eigen::Vector3d vs = relVelocity - relVelocity.dot(n)*n;
    return -forceTangential.dot(vs);
}

//- Rigid-body frictional work of a sphere (I = 2/5 m R^2, no initial spin) that hits a
//  rigid plane with normal approach speed vn > 0 and tangential speed vt >= 0,
//  restitution e and friction mu (physics 3.2):
//  gross sliding through the whole impact (vt >= 7/2 mu (1+e) vn):
//      E_s = mu (1+e) m vn [vt - 7/4 mu (1+e) vn]
//  otherwise the contact point stops slipping (ends rolling):
//      E_s = m vt^2 / 7
double rigidShearEnergy(double mass, double vn, double vt, double mu, double e);

//- True if the rigid sphere slides through the whole impact: vt >= 7/2 mu (1+e) vn.
bool rigidGrossSliding(double vn, double vt, double mu, double e);

} // namespace erosion
