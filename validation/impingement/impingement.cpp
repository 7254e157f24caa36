// Calibration study of physics 3.4: single spheres against a flat triangulated steel wall,
// run by the DEM engine and observed by the erosion accumulator, for angles 5-90 deg,
// speeds 5, 20, 60 m/s, two sizes, three friction coefficients and e = 1.0, 0.9, 0.5.
// Writes ratio.csv and prints the summary deviations (the last two lines are the
// headline figures).
//
// usage: impingement [ratio.csv] [stepsPerContact]
#include "DemScene.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

using namespace erosion_dem;

namespace {

bool inSlidingRange(double angleDeg, double mu)
{
    return std::tan(angleDeg*pi/180.0) < 1.0/(7.0*mu);
}

//- Rigid-body E_Finnie / E_s at angle alpha (physics 3.2).
double rigidRatio(double alpha, double mu, double e)
{
    const double m = 1.0, v = 1.0;
    const double es = erosion::rigidShearEnergy(m, v*std::sin(alpha), v*std::cos(alpha), mu, e);
    return erosion::finnieEnergy(m, v, alpha, mu)/es;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string csvPath = argc > 1 ? argv[1] : "ratio.csv";
    const int nc = argc > 2 ? std::atoi(argv[2]) : 50;

    const double angles[] = {5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90};
    const double speeds[] = {5, 20, 60};
    const double diameters[] = {1e-3, 3e-3};
    const double mus[] = {0.1, 0.3, 0.5};
    const double es[] = {1.0, 0.9, 0.5};

    std::ofstream csv(csvPath);
    csv << "angle,speed,size,mu,e,E_s,E_Finnie,ratio,E_s_rigid,rel_dev_rigid,"
           "rigid_ratio,sliding,restitution,contact_steps\n";
    csv.precision(10);

    double maxDevSliding = 0, maxRelRigid = 0, maxRelRigidE05 = 0, maxRatioVsRigidE05 = 0;
    double maxRelRigidAll = 0;
    std::string worstSliding, worstRigid, worstE05;
    long minSteps = 1L << 40;
    // DEM ratio at Finnie's peak angle, per (e, mu): sum and count for the mean
    std::map<std::pair<double, double>, std::pair<double, int>> peak;

    int runs = 0;
    for (const double e : es)
    for (const double mu : mus)
    for (const double v : speeds)
    for (const double d : diameters)
    {
        std::vector<double> ratios;
        for (const double ang : angles)
        {
            ImpactCase c;
            c.angleDeg = ang;
            c.speed = v;
            c.radius = 0.5*d;
            c.mu = mu;
            c.e = e;
            c.stepsPerContact = nc;
            const ImpactResult r = runImpact(c);
            ++runs;
            if (r.impingements != 1)
            {
                std::fprintf(stderr, "impingement: %d impingements at angle %g, speed %g, d %g, mu %g, e %g\n",
                    r.impingements, ang, v, d, mu, e);
                return 1;
            }
            minSteps = std::min(minSteps, r.contactSteps);
            const double alpha = ang*pi/180.0;
            // at 90 deg both energies vanish (v_t = 0): no ratio
            const double scale = 0.5*r.mass*v*v;
            const bool defined = r.shearEnergy > 1e-9*scale && r.rigidEnergy > 1e-9*scale;
            const double ratio = defined ? r.finnieEnergy/r.shearEnergy : std::nan("");
            const double relRigid = defined ? r.shearEnergy/r.rigidEnergy - 1 : std::nan("");
            const double rr = defined ? rigidRatio(alpha, mu, e) : std::nan("");
            const bool sliding = inSlidingRange(ang, mu);
            ratios.push_back(ratio);
            csv << ang << ',' << v << ',' << d << ',' << mu << ',' << e << ',' << r.shearEnergy << ','
                << r.finnieEnergy << ',' << ratio << ',' << r.rigidEnergy << ',' << relRigid << ','
                << rr << ',' << (sliding ? 1 : 0) << ',' << r.restitution << ',' << r.contactSteps << '\n';

            char tag[160];
            std::snprintf(tag, sizeof tag, "angle %g, speed %g, d %g mm, mu %g, e %g", ang, v, d*1e3, mu, e);
            if (sliding && defined)
            {
                if (e == 1.0 && std::abs(ratio - 0.25) > maxDevSliding)
                {
                    maxDevSliding = std::abs(ratio - 0.25);
                    worstSliding = tag;
                }
                if (e >= 0.9 && std::abs(relRigid) > maxRelRigid)
                {
                    maxRelRigid = std::abs(relRigid);
                    worstRigid = tag;
                }
                if (e == 0.5 && std::abs(relRigid) > maxRelRigidE05)
                {
                    maxRelRigidE05 = std::abs(relRigid);
                    worstE05 = tag;
                }
                if (e == 0.5)
                {
                    maxRatioVsRigidE05 = std::max(maxRatioVsRigidE05, std::abs(ratio - rr));
                }
                maxRelRigidAll = std::max(maxRelRigidAll, std::abs(relRigid));
            }
        }
        // ratio at Finnie's peak angle tan(2 alpha) = 2K/7, linear in the angle grid
        const double am = 0.5*std::atan(2.0/(7.0*mu))*180.0/pi;
        for (std::size_t i = 0; i + 1 < ratios.size(); ++i)
        {
            if (angles[i] <= am && am <= angles[i + 1])
            {
                const double w = (am - angles[i])/(angles[i + 1] - angles[i]);
                auto& p = peak[{e, mu}];
                p.first += (1 - w)*ratios[i] + w*ratios[i + 1];
                ++p.second;
            }
        }
    }

    std::printf("runs: %d, steps per contact >= %d requested, fewest measured: %ld\n", runs, nc, minSteps);
    std::printf("lambda = E_Finnie/E_s at Finnie's peak angle (tan 2 alpha = 2K/7), DEM mean over speeds and sizes, rigid body:\n");
    for (const auto& [key, val] : peak)
    {
        const double am = 0.5*std::atan(2.0/(7.0*key.second));
        std::printf("  e %.1f mu %.1f (peak %.1f deg): DEM %.4f, rigid %.4f\n", key.first, key.second,
            am*180/pi, val.first/val.second, rigidRatio(am, key.second, key.first));
    }
    std::printf("worst e = 1 ratio in the sliding range: %s\n", worstSliding.c_str());
    std::printf("worst E_s/rigid, e >= 0.9, sliding range: %s\n", worstRigid.c_str());
    std::printf("worst E_s/rigid, e = 0.5, sliding range: %s\n", worstE05.c_str());
    std::printf("e05_max_rel_dev_rigid: %.4f\n", maxRelRigidE05);
    std::printf("e05_max_abs_dev_ratio_vs_rigid: %.4f\n", maxRatioVsRigidE05);
    std::printf("max_abs_dev_sliding: %.4f\n", maxDevSliding);
    std::printf("max_rel_dev_rigid: %.4f\n", maxRelRigid);
    return 0;
}
