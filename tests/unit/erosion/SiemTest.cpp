// SIEM with synthetic rigid-body contact histories (src/erosion/Siem.hpp and the
// accumulator). The histories are built by impulse stepping of a rigid sphere, laid out
// as velocity Verlet hands them to observers: record j carries the force F_j = J_j/dt of
// step j and the contact-point velocity u_j before its impulse J_j (the half-step
// velocity); the slip speed changes linearly with the impulse (du = -7/2 J/m for a
// sphere). The SIEM time rule sums 1/2 J_j (u_j + u_{j+1}), which is the exact
// frictional work int u dJ of that history when the last record carries no force (the
// contact ends with zero overlap). The comparisons are therefore exact up to
// round-off: tolerance 1e-11 relative (a few thousand additions of relative error
// 1e-16 each), whatever the number of steps.
#include "Records.hpp"

#include "erosion/Error.hpp"
#include "erosion/Finnie.hpp"
#include "erosion/Siem.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace testing_erosion;
using Eigen::Vector3d;

constexpr double pi = 3.14159265358979323846;
constexpr double exactTol = 1e-11;

// A tilted frame, so that no axis-aligned shortcut can hide a projection error.
struct Frame
{
    Vector3d n, t, b;
    Frame()
    {
        n = Vector3d(0.3, -0.4, 0.866).normalized();
        t = n.cross(Vector3d(1, 0, 0)).normalized();
        b = n.cross(t);
    }
};

erosion::ErosionAccumulator makeAcc(double mu, erosion::Models models = erosion::Models())
{
    erosion::FrictionTable fr(1, 1, mu);
    return erosion::ErosionAccumulator({patch("wall", {1e-4})}, {steel()}, fr, models);
}

struct RigidResult
{
    double es = 0.0;
    double ef = 0.0;
    double faceEnergy = 0.0;
    double impacts = 0.0;
};

// Rigid sphere (no initial spin) hitting a rigid plane: half-sine normal force pulse
// carrying the normal impulse (1+e) m vn, Coulomb friction mu F_n while slipping, stick
// (no tangential force) once the slip stops.
RigidResult rigidImpact(double v, double alphaDeg, double mu, double e, int nSteps)
{
    const Frame fr;
    const double m = 2.3e-5;
    const double a = alphaDeg*pi/180.0;
    const double vn0 = v*std::sin(a);
    const double vt0 = v*std::cos(a);
    const double T = 1e-6;
    const double dt = T/nSteps;

    std::vector<double> pulse(nSteps);
    double s = 0.0;
    for (int k = 0; k < nSteps; ++k)
    {
        pulse[k] = std::sin(pi*(k + 0.5)/nSteps);
        s += pulse[k]*dt;
    }
    const double F0 = (1.0 + e)*m*vn0/s;   // discrete impulse is exactly (1+e) m vn0

    erosion::ErosionAccumulator acc = makeAcc(mu);
    RigidResult r;
    acc.setImpingementSink([&r](const erosion::Impingement& i) { r.es = i.shearEnergy; r.ef = i.finnieEnergy; });

    // first record: contact starts, no force yet, approach velocity
    const Vector3d vApp = vt0*fr.t - vn0*fr.n;
    step(acc, dt, {record(1, 0, 0, fr.n, Vector3d::Zero(), vApp, true, m)});

    double vc = vt0;     // slip speed of the contact point along t
    double vn = -vn0;    // normal velocity
    for (int k = 0; k < nSteps; ++k)
    {
        const double Fn = F0*pulse[k];
        double J = mu*Fn*dt;
        if (3.5*J/m > vc) J = vc*m/3.5;          // sticks within this step
        const Vector3d vRel = vc*fr.t + vn*fr.n; // velocity before the impulse
        step(acc, dt, {record(1, 0, 0, fr.n, -(J/dt)*fr.t, vRel, false, m)});
        vc -= 3.5*J/m;
        vn += Fn*dt/m;
    }
    // last record: overlap back to zero, no force
    step(acc, dt, {record(1, 0, 0, fr.n, Vector3d::Zero(), vc*fr.t + vn*fr.n, false, m)});
    step(acc, dt, {}, {1});
    EXPECT_NEAR(vn, e*vn0, 1e-12*vn0);
    r.faceEnergy = acc.shearImpactEnergy(0)[0];
    r.impacts = acc.wallImpacts(0)[0];
    return r;
}

TEST(Siem, RigidImpactMatchesFrictionalWork)
{
    for (const double e : {1.0, 0.9, 0.5})
    {
        for (const double mu : {0.1, 0.3, 0.5})
        {
            for (const double alpha : {3.0, 8.0, 15.0, 25.0, 40.0, 60.0, 85.0})
            {
                const double v = 20.0;
                const RigidResult r = rigidImpact(v, alpha, mu, e, 400);
                const double a = alpha*pi/180.0;
                const double ref = erosion::rigidShearEnergy(2.3e-5, v*std::sin(a), v*std::cos(a), mu, e);
                ASSERT_GT(ref, 0.0);
                EXPECT_NEAR(r.es, ref, exactTol*ref) << "e " << e << " mu " << mu << " alpha " << alpha;
                EXPECT_EQ(r.faceEnergy, r.es);
                EXPECT_EQ(r.impacts, 1.0);

                // Finnie vs SIEM for a rigid sphere: 1/4 exactly for e = 1 (physics 3.2)
                // and whenever the sphere ends rolling; above 1/4 if it slides with e < 1.
                const bool slides = erosion::rigidGrossSliding(v*std::sin(a), v*std::cos(a), mu, e);
                if (e == 1.0 || !slides)
                {
                    EXPECT_NEAR(r.ef/r.es, 0.25, 1e-10) << "e " << e << " mu " << mu << " alpha " << alpha;
                }
                else
                {
                    EXPECT_GT(r.ef/r.es, 0.25);
                }
            }
        }
    }
}

TEST(Siem, RigidGrazingLimitOfRatio)
{
    // For e < 1 at grazing angles E_Finnie / E_s -> 1 / (2 (1 + e)) (physics 3.2).
    for (const double e : {0.5, 0.9})
    {
        const RigidResult r = rigidImpact(20.0, 0.2, 0.3, e, 400);
        // at 0.2 deg the O(tan alpha) correction is ~ 7/4 mu (1+e) tan(alpha) relative
        const double corr = 1.75*0.3*(1.0 + e)*std::tan(0.2*pi/180.0);
        EXPECT_NEAR(r.ef/r.es, 1.0/(2.0*(1.0 + e)), 2.0*corr) << "e " << e;
    }
}

TEST(Siem, ConstantLoadDrag)
{
    // sphere pressed with F_N and dragged a distance L at constant slip velocity along a
    // curved path: E_s = mu F_N L; Finnie: one impingement, which does not approach the
    // wall, so f(0) = 0.
    // Straight path: exact up to round-off. (On a curved path the time rule pairs F_j
    // with the velocity one step later, an O(dphi^2) relative effect, dphi the turn per
    // step: covered in ConstantLoadDragCurved.)
    const Frame fr;
    const double mu = 0.35, FN = 2.5, V = 0.8;
    const int n = 5000;
    const double dt = 1e-5;
    erosion::ErosionAccumulator acc = makeAcc(mu);
    double L = 0.0;
    for (int k = 0; k < n; ++k)
    {
        const Vector3d dir = (0.6*fr.t + 0.8*fr.b).normalized();
        const Vector3d vRel = V*dir + 1e-3*fr.n*std::sin(k*0.1);   // normal jitter: no work
        step(acc, dt, {record(7, 0, 0, fr.n, -mu*FN*dir, vRel, k == 0, 1e-3)});
        L += V*dt;
    }
    // live contact: reported with pending, not committed
    EXPECT_NEAR(sum(acc.shearImpactEnergy(0)), mu*FN*L, exactTol*mu*FN*L);
    EXPECT_EQ(sum(acc.shearImpactEnergy(0, erosion::Report::committed)), 0.0);
    step(acc, dt, {}, {7});
    EXPECT_NEAR(sum(acc.shearImpactEnergy(0, erosion::Report::committed)), mu*FN*L, exactTol*mu*FN*L);
    EXPECT_EQ(sum(acc.wallImpacts(0)), 1.0);
    // the synthetic tangent is perpendicular to n up to round-off (|v.n| <~ 1e-15 |v|),
    // so f(alpha) <= 4 mu sin(alpha) <= 4 mu 1e-15: Finnie is zero up to that bound
    EXPECT_LE(sum(acc.erosionVolumeFinnie(0)), 0.25*0.5*1e-3*V*V*4*mu*1e-15/2e9);
    EXPECT_NEAR(sum(acc.erosionVolumeSIEM(0)), 0.25*mu*FN*L/2e9, exactTol*0.25*mu*FN*L/2e9);
}

TEST(Siem, ConstantLoadDragCurved)
{
    // dragged along an arc turning by dphi per step: E_s = mu F_N L (1 - O(dphi^2/4)),
    // tolerance dphi^2 relative.
    const Frame fr;
    const double mu = 0.35, FN = 2.5, V = 0.8, dt = 1e-5;
    const int n = 5000;
    const double dphi = 2*pi/n;
    erosion::ErosionAccumulator acc = makeAcc(mu);
    for (int k = 0; k < n; ++k)
    {
        const Vector3d dir = std::cos(k*dphi)*fr.t + std::sin(k*dphi)*fr.b;
        step(acc, dt, {record(7, 0, 0, fr.n, -mu*FN*dir, V*dir, k == 0, 1e-3)});
    }
    step(acc, dt, {}, {7});
    const double ref = mu*FN*V*n*dt;
    EXPECT_NEAR(acc.committedShearEnergy(), ref, dphi*dphi*ref);
    EXPECT_EQ(acc.nImpingements(), 1u);
    EXPECT_EQ(sum(acc.wallImpacts(0)), 1.0);
}

TEST(Siem, SlideUntilRolling)
{
    // A rigid sphere set down sliding at v0 under a constant load: the slip stops after
    // an impulse 2/7 m v0 and the work is m v0^2 / 7, independent of mu and F_N.
    const Frame fr;
    const double m = 4e-4, v0 = 3.0;
    for (const double mu : {0.1, 0.6})
    {
        erosion::ErosionAccumulator acc = makeAcc(mu);
        const double FN = 0.7, dt = 1e-5;
        double vc = v0;
        step(acc, dt, {record(3, 0, 0, fr.n, Vector3d::Zero(), v0*fr.b, true, m)});
        int k = 0;
        while (vc > 0.0 && k < 1000000)
        {
            double J = mu*FN*dt;
            if (3.5*J/m > vc) J = vc*m/3.5;
            step(acc, dt, {record(3, 0, 0, fr.n, -(J/dt)*fr.b, vc*fr.b, false, m)});
            vc -= 3.5*J/m;
            ++k;
        }
        // rolling: no tangential force any more
        step(acc, dt, {record(3, 0, 0, fr.n, Vector3d::Zero(), vc*fr.b, false, m)});
        step(acc, dt, {}, {3});
        EXPECT_NEAR(acc.committedShearEnergy(), m*v0*v0/7.0, exactTol*m*v0*v0/7.0) << "mu " << mu;
    }
}

TEST(Siem, PowerUsesTangentialPartOnly)
{
    const Vector3d n = Vector3d(1, 2, 2).normalized();
    const Vector3d t = n.cross(Vector3d(0, 0, 1)).normalized();
    // normal velocity does no shear work even against a (mis-specified) normal part of F_t
    EXPECT_NEAR(erosion::shearImpactPower(t + 0.5*n, 3.0*n, n), 0.0, 1e-15);
    EXPECT_NEAR(erosion::shearImpactPower(-2.0*t, 1.5*t + 4.0*n, n), 3.0, 1e-14);
    EXPECT_NEAR(erosion::shearImpactPower(2.0*t, 1.5*t, n), -3.0, 1e-14);
}

TEST(Siem, DrivingForceGivesNoNegativeErosion)
{
    // A tangential force that pushes the particle along its slip (a moving wall doing
    // work) gives a negative total: clipped to 0, kept in discardedEnergy().
    const Vector3d n(0, 0, 1);
    erosion::ErosionAccumulator acc = makeAcc(0.3);
    for (int k = 0; k < 10; ++k)
    {
        step(acc, 1e-4, {record(5, 0, 0, n, Vector3d(0.1, 0, 0), Vector3d(1, 0, 0), k == 0)});
    }
    EXPECT_EQ(acc.shearImpactEnergy(0)[0], 0.0);   // pending negative reports as 0
    step(acc, 1e-4, {}, {5});
    EXPECT_EQ(acc.shearImpactEnergy(0)[0], 0.0);
    EXPECT_NEAR(acc.discardedEnergy(), -10*0.1*1e-4, 1e-18);
    EXPECT_EQ(acc.nImpingements(), 1u);
}

TEST(Siem, RigidReferenceFormula)
{
    // hand values: m = 1, vn = 1, vt = 5, mu = 0.2, e = 1: sliding (5 >= 3.5*0.2*2 = 1.4)
    //   E = 0.2*2*1*(5 - 1.75*0.4) = 0.4*4.3 = 1.72
    EXPECT_NEAR(erosion::rigidShearEnergy(1.0, 1.0, 5.0, 0.2, 1.0), 1.72, 1e-14);
    // vt = 1 < 1.4: rolling, E = 1/7
    EXPECT_NEAR(erosion::rigidShearEnergy(1.0, 1.0, 1.0, 0.2, 1.0), 1.0/7.0, 1e-15);
    // continuity at vt = 3.5 mu (1+e) vn: mu(1+e)vn (3.5 - 1.75) mu (1+e) vn = 1.75 (mu(1+e)vn)^2
    // = (3.5 mu (1+e) vn)^2 / 7
    const double vt = 3.5*0.2*1.5*1.0;
    EXPECT_NEAR(erosion::rigidShearEnergy(1.0, 1.0, vt, 0.2, 0.5), vt*vt/7.0, 1e-14);
}

} // namespace
